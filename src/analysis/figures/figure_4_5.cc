#include "analysis/figures/figure_4_5.h"

#include <cmath>
#include <limits>
#include <string>

#include "analytic/plants.h"
#include "controllers/registry.h"
#include "core/enum_names.h"
#include "core/parameter_error.h"
#include "closed_loop/closed_loop.h"

namespace wiper::figures {

namespace {

double sample_std(const std::vector<double>& values) {
  if (values.size() < 2) return 0.0;
  double mean = 0;
  for (double v : values) mean += v;
  mean /= static_cast<double>(values.size());
  double sum = 0;
  for (double v : values) sum += (v - mean) * (v - mean);
  return std::sqrt(sum / static_cast<double>(values.size() - 1));
}

controllers::ControllerSpec law_spec(const Figure45Options& options, Figure45Law law,
                                     double noise_level, std::uint64_t seed) {
  controllers::ControllerSpec spec;
  spec.name = law == Figure45Law::kBlindMirror ? "blind_mirror" : "deadbeat";
  spec.parameters = {{"noise_level", format_number(noise_level)},
                     {"noise_seed", std::to_string(seed)}};
  // emplace, not operator=(const char*): g++ 12 warns falsely (-Wrestrict) on the latter.
  switch (law) {
    case Figure45Law::kBlindMirror: spec.parameters.emplace("kappa1", format_number(options.kappa1)); break;
    case Figure45Law::kGammaZero: spec.parameters.emplace("gamma_mps2", std::string(1, '0')); break;
    case Figure45Law::kGammaStat: spec.parameters.emplace("gamma_mps2", std::string("gamma_stat")); break;
    case Figure45Law::kGammaDyn: spec.parameters.emplace("gamma_mps2", std::string("gamma_dyn")); break;
  }
  spec.reference = controllers::ReferenceSchedule({{1, 0.0, options.g_mps2 / 2.0, {}}});
  return spec;
}

}  // namespace

const char* to_string(Figure45Law law) {
  return enum_name<Figure45Law::kGammaDyn>(law, {"blind_mirror", "gamma_0", "gamma_stat", "gamma_dyn"});
}

void Figure45Options::validate() const {
  const double inf = std::numeric_limits<double>::infinity();
  for (double level : noise_levels)
    require_in_range("figure_4_5.noise_level", level, 0.0, 1.0, Bound::kClosed, Bound::kClosed);
  require_in_range("figure_4_5.seeds", seeds, 1, 10000, Bound::kClosed, Bound::kClosed);
  require_in_range("figure_4_5.transient_impacts", transient_impacts, 2, 100000, Bound::kClosed,
                   Bound::kClosed);
  require_in_range("figure_4_5.measured_impacts", measured_impacts, 2, 100000, Bound::kClosed,
                   Bound::kClosed);
  require_positive("figure_4_5.g_mps2", g_mps2, "m/s^2");
  require_in_range("figure_4_5.restitution", restitution, 0.0, 1.0, Bound::kOpen, Bound::kOpen);
  require_in_range("figure_4_5.kappa1", kappa1, 0.0, inf, Bound::kClosed, Bound::kOpen, "s^2/m^2");
  require_in_range("figure_4_5.tick_s", tick_s, 1e-6, 0.05, Bound::kClosed, Bound::kClosed, "s");
  require_positive("figure_4_5.paddle_range_m", paddle_range_m, "m");
}

bool figure_4_5_run(const Figure45Options& options, Figure45Law law, double noise_level,
                    std::uint64_t seed, Figure45Sample& sample) {
  const double v_star = options.g_mps2 / 2.0;
  analytic::BallPlantConfig config;
  config.model.g_mps2 = options.g_mps2;
  config.model.restitution = options.restitution;
  config.paddle_min_m = -options.paddle_range_m;
  config.paddle_max_m = options.paddle_range_m;
  config.ball_height_m = 0.0;  // thrown from the reference: (s, v) = (0, v*)
  config.ball_velocity_mps = v_star;
  analytic::BallPlant plant(config);
  controllers::ControllerRegistry registry;
  controllers::register_builtin_controllers(registry);
  auto controller = registry.create(law_spec(options, law, noise_level, seed), PlantKind::kBall);
  sensors::ImpactSensor sensor({}, 1);
  const int impacts = options.transient_impacts + options.measured_impacts;
  closed_loop::ClosedLoopOptions loop;
  loop.tick_s = options.tick_s;
  loop.max_impacts = impacts;
  loop.duration_s = 4.0 * impacts * 2.0 * v_star / options.g_mps2;
  const closed_loop::ClosedLoopResult result =
      closed_loop::run_closed_loop(plant, *controller, sensor, plant.nominal_constants(), loop);
  if (result.outcome != closed_loop::RunOutcome::kCompleted ||
      static_cast<int>(result.true_impacts.size()) < impacts)
    return false;
  std::vector<double> velocity, position;
  for (int k = options.transient_impacts; k < impacts; ++k) {
    const TrueImpact& impact = result.true_impacts[k];
    velocity.push_back((impact.normal_velocity_after + impact.arm_velocity) / v_star);
    position.push_back(options.g_mps2 * impact.arm_position / (v_star * v_star));
  }
  sample.std_velocity = sample_std(velocity);
  sample.std_position = sample_std(position);
  return true;
}

std::vector<Figure45Row> figure_4_5(const Figure45Options& options) {
  options.validate();
  std::vector<Figure45Row> rows;
  for (Figure45Law law : options.laws) {
    for (double level : options.noise_levels) {
      Figure45Row row;
      row.law = law;
      row.noise_level = level;
      std::vector<double> stds;
      double position = 0;
      for (int i = 0; i < options.seeds; ++i) {
        Figure45Sample sample;
        if (!figure_4_5_run(options, law, level, options.first_seed + static_cast<std::uint64_t>(i),
                            sample)) {
          ++row.failed_runs;
          continue;
        }
        stds.push_back(sample.std_velocity);
        position += sample.std_position;
      }
      row.seeds = static_cast<int>(stds.size());
      row.std_velocity = row.std_velocity_spread = row.std_position =
          std::numeric_limits<double>::quiet_NaN();  // no completed run: no data
      if (row.seeds > 0) {
        double mean = 0;
        for (double s : stds) mean += s;
        row.std_velocity = mean / row.seeds;
        row.std_velocity_spread = sample_std(stds);
        row.std_position = position / row.seeds;
      }
      rows.push_back(row);
    }
  }
  return rows;
}

}  // namespace wiper::figures
