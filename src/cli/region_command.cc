// `wiper analytic region FIGURE`: the data of a thesis stability figure as CSV,
// drawn by gnuplot as PNG and SVG.

#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "cli/analysis_report.h"
#include "cli/analytic_commands.h"
#include "cli/exit_codes.h"
#include "cli/region_figures.h"
#include "core/parameter_error.h"

namespace wiper::cli {

void register_region(CLI::App& analytic, std::function<int()>& action) {
  auto request = std::make_shared<RegionRequest>();
  auto json = std::make_shared<bool>(false);
  CLI::App* command = analytic.add_subcommand(
      "region", "A stability figure of the thesis as CSV, PNG and SVG (gnuplot)");
  const std::map<std::string, RegionFigure> figures{{"6.5a", RegionFigure::kFig65a},
                                                    {"6.5b", RegionFigure::kFig65b},
                                                    {"6.6", RegionFigure::kFig66},
                                                    {"6.8", RegionFigure::kFig68},
                                                    {"ball", RegionFigure::kBall}};
  command
      ->add_option("figure", request->figure,
                   "6.5a: (1,1) over theta and e; 6.5b: (3,2); 6.6: square wedge over e; "
                   "6.8: (2,1) cells over theta and A; ball: windows (3.17) and (6.43)")
      ->required()
      ->transform(CLI::CheckedTransformer(figures, CLI::ignore_case));
  command->add_option("--out", request->out_dir, "output directory (default out/region-FIGURE)");
  command->add_option("--e", request->e_values, "restitution values (default: the figure's)")
      ->delimiter(',');
  command->add_option("--theta-step-deg", request->theta_step_deg, "theta grid step [deg]");
  command->add_option("--amplitude-step-deg", request->amplitude_step_deg,
                      "amplitude grid step of Fig. 6.8 [deg]");
  command->add_option("--samples", request->samples, "amplitude samples before refinement")
      ->capture_default_str();
  command->add_option("--incline-deg", request->incline_deg, "table tilt [deg]")
      ->capture_default_str();
  command->add_option("--n", request->ball_n, "the ball's period-n orbit (figure ball)")
      ->capture_default_str();
  command->add_flag("--no-plot", request->skip_plot, "write the CSV only");
  const std::map<std::string, bool> models{{"rotational", false}, {"planar", true}};
  command
      ->add_option("--model", request->exact,
                   "rotational (map B~, default) or planar (the exact model (5.1)-(5.2), drawn "
                   "over B~; figures 6.5a, 6.5b, 6.8)")
      ->transform(CLI::CheckedTransformer(models, CLI::ignore_case));
  command->add_option("--puck-radius-m", request->puck_radius_m, "planar: puck radius [m]")
      ->capture_default_str();
  command->add_option("--pivot-separation-m", request->pivot_separation_m,
                      "planar: distance between the arms' pivots [m]")
      ->capture_default_str();
  command->add_option("--arm-length-m", request->arm_length_m, "planar: arm length [m]")
      ->capture_default_str();
  command->add_option("--omega", request->omega_radps,
                      "planar: frequency [rad/s] (default 1.1 pi for 6.5, 6.4 for 6.8)");
  command->add_option("--exact-samples", request->exact_samples,
                      "planar: amplitude samples per theta before refinement (6.5)")
      ->capture_default_str();
  command->add_flag("--json", *json, "print machine-readable JSON instead of tables");
  command->callback([&action, request, json] {
    action = [request, json] {
      const Json report = compute_region(*request);
      std::cout << (*json ? report.dump(2) + "\n" : render_text(report));
      return kExitOk;
    };
  });
}

}  // namespace wiper::cli
