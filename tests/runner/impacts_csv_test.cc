// impacts.csv carries the object's state at each true impact beside the
// impact's own figures (docs/recording.md), one layout for every plant: the
// normal component of the recorded velocities is the normal velocity the
// plant reported, the centre sits where the impact happened, friction changes
// the spin and its absence does not, and what a plant cannot know is nan.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../csv_columns.h"
#include "runner/run_directory.h"
#include "runner/scenario_run.h"
#include "scenario/loader.h"

namespace wiper::runner {
namespace {

using test::CsvColumns;

const std::string kScenarios = WIPER_SCENARIO_DIR;
const std::vector<std::string> kStateColumns = {"x_m",          "y_m",          "vx_before_mps",   "vy_before_mps",
                                                "spin_before_radps", "vx_after_mps", "vy_after_mps", "spin_after_radps"};

struct Written {
  scenario::Scenario scenario;
  CsvColumns impacts;
  std::vector<size_t> true_rows, measured_rows;
};

// Runs a bundled scenario with `overrides` and reads back its impacts.csv.
Written run(const std::string& name, std::vector<std::string> overrides) {
  scenario::LoadOptions load;
  load.overrides = std::move(overrides);
  load.overrides.push_back("output.write=[impacts, detections]");
  const scenario::Scenario s = scenario::load_scenario(kScenarios + "/" + name + ".yaml", load);
  ScenarioRunOptions options;
  options.record_frames = false;
  const auto dir = std::filesystem::temp_directory_path() / ("wiper-impacts-csv-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  write_run_directory(run_scenario(s, options), dir);
  std::ifstream file(dir / "impacts.csv", std::ios::binary);
  std::stringstream text;
  text << file.rdbuf();
  std::filesystem::remove_all(dir);
  Written out{s, CsvColumns(text.str()), {}, {}};
  for (size_t row = 0; row < out.impacts.size(); ++row)
    (out.impacts.text(row, "source") == "true" ? out.true_rows : out.measured_rows).push_back(row);
  return out;
}

// A Wiper arm at an impact: its inner face's inward normal and the normal
// rate of its contact point, from the row's own columns (docs/recording.md).
struct Face {
  double nx, ny, px, py;  // normal, pivot
  double rate;            // the contact point's velocity along the normal
};
Face wiper_face(const Written& w, size_t row) {
  const CsvColumns& c = w.impacts;
  const double a = w.scenario.plant.theta_rad - c.number(row, "arm_position");
  const double half_d = w.scenario.plant.pivot_separation_m / 2;
  const bool right = c.text(row, "arm") == "0";
  // The arm turns about its pivot: its contact point, contact_position_m out,
  // moves along the normal at that distance times the intrinsic rate.
  const double rate = c.number(row, "contact_position_m") * c.number(row, "arm_velocity");
  return right ? Face{-std::cos(a), std::sin(a), half_d, 0, rate} : Face{std::cos(a), std::sin(a), -half_d, 0, rate};
}

double normal_before(const Written& w, size_t row, const Face& f) {
  return w.impacts.number(row, "vx_before_mps") * f.nx + w.impacts.number(row, "vy_before_mps") * f.ny - f.rate;
}
double normal_after(const Written& w, size_t row, const Face& f) {
  return w.impacts.number(row, "vx_after_mps") * f.nx + w.impacts.number(row, "vy_after_mps") * f.ny - f.rate;
}
double spin_change(const Written& w, size_t row) {
  return w.impacts.number(row, "spin_after_radps") - w.impacts.number(row, "spin_before_radps");
}

// What every Wiper run with recorded states shows: the documented header,
// finite states on the true rows, nan on the measured ones, the centre one
// puck radius off the face, the normal velocity before as the plant reported.
void expect_wiper_states(const Written& w, size_t min_impacts) {
  const CsvColumns& c = w.impacts;
  std::string header;
  for (const std::string& name : c.header()) header.append(header.empty() ? "" : ",").append(name);
  EXPECT_EQ(header,
            "source,k,t_s,arm,contact_position_m,normal_velocity_before_mps,normal_velocity_after_mps,arm_position,"
            "arm_velocity,x_m,y_m,vx_before_mps,vy_before_mps,spin_before_radps,vx_after_mps,vy_after_mps,"
            "spin_after_radps,matching_k");
  ASSERT_GE(w.true_rows.size(), min_impacts);
  EXPECT_FALSE(w.measured_rows.empty());
  for (size_t row : w.measured_rows)
    for (const std::string& name : kStateColumns) EXPECT_TRUE(std::isnan(c.number(row, name))) << row << " " << name;
  for (size_t row : w.true_rows) {
    for (const std::string& name : kStateColumns) EXPECT_TRUE(std::isfinite(c.number(row, name))) << row << " " << name;
    const Face f = wiper_face(w, row);
    const double gap = (c.number(row, "x_m") - f.px) * f.nx + (c.number(row, "y_m") - f.py) * f.ny;
    EXPECT_NEAR(gap, w.scenario.plant.puck_radius_m, 1e-9) << "row " << row;
    EXPECT_NEAR(normal_before(w, row, f), c.number(row, "normal_velocity_before_mps"), 1e-9) << "row " << row;
  }
}

TEST(ImpactsCsv, PhysicsRowsHoldThePucksStateAndFrictionSpinsIt) {
  const Written w = run("wiper_period_one_physics", {"stop.duration_s=10"});
  expect_wiper_states(w, 8);
  const CsvColumns& c = w.impacts;
  for (size_t k = 0; k < w.true_rows.size(); ++k) {
    const size_t row = w.true_rows[k];
    // normal_velocity_after_mps is relative to the arm's rate after the
    // impact, which the 4 kg arm's recoil has changed from arm_velocity.
    const double after = c.number(row, "normal_velocity_after_mps");
    EXPECT_NEAR(normal_after(w, row, wiper_face(w, row)), after, 0.1 * after) << "row " << row;
    EXPECT_GT(std::abs(spin_change(w, row)), 0.01) << "row " << row << ": friction 0.3 at an oblique impact";
    // Between two impacts nothing turns the puck on the air table.
    if (k > 0) {
      EXPECT_NEAR(c.number(row, "spin_before_radps"), c.number(w.true_rows[k - 1], "spin_after_radps"), 1e-9)
          << "row " << row;
    }
  }
}

TEST(ImpactsCsv, WithoutFrictionThePhysicsLeavesTheSpinAlone) {
  const Written w = run("wiper_period_one_physics", {"stop.duration_s=10", "plant.friction=0"});
  expect_wiper_states(w, 8);
  // Bullet's contact points lie a hair off the line of centres: a few 1e-4 rad/s at most.
  for (size_t row : w.true_rows) EXPECT_LT(std::abs(spin_change(w, row)), 1e-3) << "row " << row;
}

TEST(ImpactsCsv, ExactPlanarRowsAgreeWithTheirNormalVelocities) {
  // The physics scenario's puck, a 3 cm disc, on the exact planar model.
  const Written w = run("wiper_period_one_physics", {"stop.duration_s=10", "plant.backend=exact-planar",
                                                     "plant.physics_mode=", "plant.arm_mass_kg=", "motors=",
                                                     "plant.puck_radius_m=0.03"});
  expect_wiper_states(w, 8);
  const CsvColumns& c = w.impacts;
  for (size_t row : w.true_rows) {
    // Rigid arms that follow their commands exactly: the rate does not jump.
    EXPECT_NEAR(normal_after(w, row, wiper_face(w, row)), c.number(row, "normal_velocity_after_mps"), 1e-9) << row;
    EXPECT_EQ(c.number(row, "spin_before_radps"), 0.0);
    EXPECT_EQ(c.number(row, "spin_after_radps"), 0.0);
  }
}

TEST(ImpactsCsv, TheMapHasTheSameColumnsAllNan) {
  const Written w = run("wiper_period_one_open_loop", {"stop.impacts=10"});
  ASSERT_EQ(w.true_rows.size(), 10u);
  for (const std::string& name : kStateColumns) EXPECT_TRUE(w.impacts.has(name)) << name;
  for (size_t row : w.true_rows) {
    EXPECT_TRUE(std::isfinite(w.impacts.number(row, "normal_velocity_before_mps")));
    for (const std::string& name : kStateColumns) EXPECT_TRUE(std::isnan(w.impacts.number(row, name))) << name;
  }
}

// The square wedge: edge i's inward normal n_right = (-c, c), n_left = (c, c),
// the edge through arm_position * n; the exact model's puck is a point.
void expect_square_wedge_states(const Written& w, double centre_above_edge_m) {
  const CsvColumns& c = w.impacts;
  const double h = std::sqrt(0.5);
  ASSERT_GE(w.true_rows.size(), 10u);
  for (size_t row : w.true_rows) {
    const double nx = c.text(row, "arm") == "0" ? -h : h, ny = h;
    const double height = c.number(row, "x_m") * nx + c.number(row, "y_m") * ny;
    EXPECT_NEAR(height - c.number(row, "arm_position"), centre_above_edge_m, 1e-9) << "row " << row;
    const double before = c.number(row, "vx_before_mps") * nx + c.number(row, "vy_before_mps") * ny;
    EXPECT_NEAR(before - c.number(row, "arm_velocity"), c.number(row, "normal_velocity_before_mps"), 1e-9) << row;
  }
}

TEST(ImpactsCsv, SquareWedgeRowsHoldThePucksStateOnBothBackends) {
  const Written exact = run("square_wedge_phase_locked", {"stop.impacts=20"});
  expect_square_wedge_states(exact, 0.0);
  const CsvColumns& c = exact.impacts;
  for (size_t k = 0; k < exact.true_rows.size(); ++k) {
    const size_t row = exact.true_rows[k];
    const double h = std::sqrt(0.5), nx = c.text(row, "arm") == "0" ? -h : h;
    const double after = c.number(row, "vx_after_mps") * nx + c.number(row, "vy_after_mps") * h;
    EXPECT_NEAR(after - c.number(row, "arm_velocity"), c.number(row, "normal_velocity_after_mps"), 1e-9) << row;
    EXPECT_EQ(c.number(row, "spin_after_radps"), 0.0);
    if (k == 0) continue;
    const size_t last = exact.true_rows[k - 1];
    const double dt = c.number(row, "t_s") - c.number(last, "t_s"), g = exact.scenario.plant.g_mps2;
    // Thrown above the vertex, the puck meets both edges at once: one state
    // before the instant and one after, on both rows.
    if (dt == 0) {
      for (const std::string& name : kStateColumns)
        EXPECT_EQ(c.text(row, name), c.text(last, name)) << "row " << row << " " << name;
      continue;
    }
    // Otherwise the state after the last impact flies to the state before this one.
    EXPECT_NEAR(c.number(last, "x_m") + c.number(last, "vx_after_mps") * dt, c.number(row, "x_m"), 1e-12) << row;
    EXPECT_NEAR(c.number(last, "y_m") + c.number(last, "vy_after_mps") * dt - g * dt * dt / 2, c.number(row, "y_m"),
                1e-12) << row;
    EXPECT_NEAR(c.number(last, "vx_after_mps"), c.number(row, "vx_before_mps"), 1e-12) << row;
    EXPECT_NEAR(c.number(last, "vy_after_mps") - g * dt, c.number(row, "vy_before_mps"), 1e-12) << row;
  }
  const Written physics = run("square_wedge_phase_locked", {"stop.impacts=20", "plant.backend=physics"});
  expect_square_wedge_states(physics, physics.scenario.plant.puck_radius_m);
}

TEST(ImpactsCsv, BallRowsHoldTheBallOnThePaddlesAxis) {
  const Written w = run("ball_deadbeat_figure_4_3", {});
  const CsvColumns& c = w.impacts;
  ASSERT_EQ(w.true_rows.size(), 15u);
  for (size_t row : w.true_rows) {
    EXPECT_EQ(c.number(row, "x_m"), 0.0);
    EXPECT_EQ(c.number(row, "y_m"), c.number(row, "arm_position"));  // a point ball, where the paddle is
    EXPECT_EQ(c.number(row, "vx_before_mps"), 0.0);
    const double paddle = c.number(row, "arm_velocity");
    EXPECT_NEAR(c.number(row, "vy_before_mps") - paddle, c.number(row, "normal_velocity_before_mps"), 1e-12);
    EXPECT_NEAR(c.number(row, "vy_after_mps") - paddle, c.number(row, "normal_velocity_after_mps"), 1e-12);
  }
}

}  // namespace
}  // namespace wiper::runner
