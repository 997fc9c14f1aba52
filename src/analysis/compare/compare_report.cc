#include "analysis/compare/compare_report.h"

#include <cmath>
#include <complex>

#include "core/units.h"
#include "report/atomic_file.h"
#include "report/csv_table.h"
#include "report/gnuplot_figure.h"
#include "report/text_table.h"

namespace wiper::compare {

namespace {

using Json = nlohmann::json;

// JSON has no NaN: absent figures are null.
Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json statistics_json(const ErrorStatistics& s) {
  return {{"count", s.count}, {"mean", number(s.mean)}, {"rms", number(s.rms)},
          {"max_abs", number(s.max_abs)}, {"max_relative", number(s.max_relative)}};
}

Json model_json(const ModelErrorStatistics& s) {
  return {{"predicted", s.predicted}, {"failed", s.failed},
          {"time_s", statistics_json(s.time)}, {"position_m", statistics_json(s.position)},
          {"velocity_before_mps", statistics_json(s.velocity_before)},
          {"velocity_after_mps", statistics_json(s.velocity_after)}};
}

Json vector_json(const Eigen::Vector4d& v) { return {v[0], v[1], v[2], v[3]}; }

Json matrix_json(const Eigen::Matrix4d& m) {
  Json rows = Json::array();
  for (int i = 0; i < 4; ++i) rows.push_back({m(i, 0), m(i, 1), m(i, 2), m(i, 3)});
  return rows;
}

Json spectrum_json(const analytic::Spectrum& s) {
  Json values = Json::array();
  for (const auto& z : s.eigenvalues) values.push_back({{"re", z.real()}, {"im", z.imag()}, {"modulus", std::abs(z)}});
  return {{"eigenvalues", values}, {"spectral_radius", s.spectral_radius}, {"verdict", analytic::to_string(s.verdict)}};
}

Json fit_json(const ReturnMapFit& f) {
  if (!f.ok) return {{"ok", false}, {"reason", f.reason}};
  Json j = spectrum_json(f.spectrum);
  j["ok"] = true;
  j["fixed_point"] = vector_json(f.fixed_point);
  j["start_residual"] = number(f.start_residual);
  j["fixed_point_residual"] = number(f.residual);
  j["newton_steps"] = f.newton_steps;
  j["shots"] = f.shots;
  j["perturbation"] = f.step;
  j["fit_residual"] = number(f.fit_residual);
  j["jacobian"] = matrix_json(f.jacobian);
  return j;
}

Json steady_json(const SteadyState& s) {
  Json edges = Json::array();
  for (const EdgeSteadyState& e : s.edge)
    edges.push_back({{"impacts", e.impacts}, {"contact_mean_m", number(e.contact_mean_m)},
                     {"contact_std_m", number(e.contact_std_m)}, {"phase_mean_rad", number(e.phase_mean_rad)},
                     {"phase_std_rad", number(e.phase_std_rad)}, {"Vr_mean_mps", number(e.Vr_mean)},
                     {"Vn_mean_mps", number(e.Vn_mean)}, {"R_mean_m", number(e.R_mean)}});
  return {{"first_impact", s.first_k}, {"impacts", s.impacts},
          {"flight_mean_s", number(s.flight_mean_s)}, {"flight_std_s", number(s.flight_std_s)},
          {"right", edges[0]}, {"left", edges[1]},
          {"predicted", {{"flight_s", number(s.predicted_flight_s)}, {"contact_m", number(s.predicted_contact_m)},
                         {"phase_right_rad", number(s.predicted_phase_rad[0])},
                         {"phase_left_rad", number(s.predicted_phase_rad[1])},
                         {"Vr_mps", number(s.predicted_Vr)}, {"Vn_mps", number(s.predicted_Vn)},
                         {"R_m", number(s.predicted_R)}}}};
}

std::string cell(double v, int digits = 4) { return std::isfinite(v) ? report::fixed_digits(v, digits) : "-"; }

std::string eigenvalue_text(const std::complex<double>& z) {
  std::string text = report::fixed_digits(z.real(), 5);
  if (z.imag() != 0) text.append(z.imag() > 0 ? " + " : " - ").append(report::fixed_digits(std::abs(z.imag()), 5)).append("i");
  return text;
}

}  // namespace

Json compare_json(const CompareResult& r) {
  Json j{{"scenario", r.name}, {"physics_mode", r.physics_mode},
         {"outcome", closed_loop::to_string(r.loop.outcome)}, {"reason", r.loop.reason},
         {"impacts", r.records.size()}, {"end_time_s", r.loop.end_time_s},
         {"one_step", {{"exact_planar", model_json(r.planar_errors)}, {"map", model_json(r.map_errors)}}},
         {"notes", r.notes}};
  if (r.orbit)
    j["orbit"] = {{"amplitude_rad", r.orbit->orbit.amplitude}, {"omega_radps", r.orbit->orbit.kinematics.omega_radps},
                  {"n", r.orbit->orbit.kinematics.label.n}, {"m", r.orbit->orbit.kinematics.label.m},
                  {"phase_offset_rad", r.orbit->phase_offset_rad},
                  {"phase_right_rad", r.orbit->orbit.phase_right_rad}, {"phase_left_rad", r.orbit->orbit.phase_left_rad}};
  if (r.steady) {
    j["steady_state"] = steady_json(*r.steady);
    j["one_step_steady"] = {{"exact_planar", model_json(r.planar_steady_errors)}, {"map", model_json(r.map_steady_errors)}};
  }
  if (r.jacobian) {
    const JacobianComparison& c = *r.jacobian;
    Json map = spectrum_json(c.analytic);
    map["fixed_point"] = vector_json(c.analytic_fixed_point);
    map["jacobian"] = matrix_json(c.analytic_jacobian);
    j["return_map"] = {{"coordinates", "(omega/g Vr, omega/g Vn, omega^2/(pi g) R, omega t + phi0 - phi_edge) (6.63)"},
                       {"reference_impact_t_s", c.reference_t_s},
                       {"physics_shot_error", number(c.physics_shot_error)},
                       {"planar_shot_error", number(c.planar_shot_error)},
                       {"physics", fit_json(c.physics)}, {"exact_planar", fit_json(c.planar)}, {"map", map}};
  }
  return j;
}

std::string compare_csv(const CompareResult& r) {
  report::CsvTable table({"k", "t_s", "arm", "flight_s", "planar_status", "planar_time_error_s",
                          "planar_position_error_m", "planar_velocity_before_error_mps",
                          "planar_velocity_after_error_mps", "map_status", "map_time_error_s",
                          "map_position_error_m", "map_velocity_before_error_mps", "map_velocity_after_error_mps"});
  for (const ImpactComparison& c : r.impacts) {
    auto& row = table.add_row().add(c.k).add(c.t_s).add(c.arm).add(c.flight_s);
    for (const OneStepError* e : {&c.planar, &c.map})
      row.add(e->status).add(e->time_s).add(e->position_m).add(e->velocity_before_mps).add(e->velocity_after_mps);
  }
  return table.to_string();
}

std::string eigenvalues_csv(const CompareResult& r) {
  report::CsvTable table({"model", "re", "im", "modulus"});
  if (!r.jacobian) return table.to_string();
  const auto add = [&](const char* model, const analytic::Spectrum& s) {
    for (const auto& z : s.eigenvalues) table.add_row().add(model).add(z.real()).add(z.imag()).add(std::abs(z));
  };
  if (r.jacobian->physics.ok) add("physics", r.jacobian->physics.spectrum);
  if (r.jacobian->planar.ok) add("exact-planar", r.jacobian->planar.spectrum);
  add("map", r.jacobian->analytic);
  return table.to_string();
}

std::string compare_table(const CompareResult& r) {
  std::string out = "compare " + r.name + " (physics " + r.physics_mode + "): " + closed_loop::to_string(r.loop.outcome);
  if (!r.loop.reason.empty()) out.append(" (").append(r.loop.reason).append(")");
  out.append(", ").append(std::to_string(r.records.size())).append(" impacts\n\none-step errors, max |prediction - physics| (relative)\n");
  report::TextTable errors({"model", "window", "predicted", "failed", "time [s]", "position [m]", "v before [m/s]", "v after [m/s]"});
  const auto add = [&](const char* model, const char* window, const ModelErrorStatistics& s) {
    const auto pair = [](const ErrorStatistics& e) { return cell(e.max_abs, 3) + " (" + cell(e.max_relative, 2) + ")"; };
    errors.add_row({model, window, std::to_string(s.predicted), std::to_string(s.failed), pair(s.time), pair(s.position),
                    pair(s.velocity_before), pair(s.velocity_after)});
  };
  add("exact planar", "all", r.planar_errors);
  add("map B~", "all", r.map_errors);
  if (r.steady) {
    add("exact planar", "steady", r.planar_steady_errors);
    add("map B~", "steady", r.map_steady_errors);
  }
  out += errors.to_string();
  if (r.steady) {
    const SteadyState& s = *r.steady;
    out.append("\nsteady state (impacts ").append(std::to_string(s.first_k)).append("..) against the orbit's fixed point\n");
    report::TextTable steady({"figure", "physics right", "physics left", "fixed point"});
    steady.add_row({"flight [s]", cell(s.flight_mean_s, 7), "", cell(s.predicted_flight_s, 7)});
    steady.add_row({"contact from pivot [m]", cell(s.edge[0].contact_mean_m, 5), cell(s.edge[1].contact_mean_m, 5), cell(s.predicted_contact_m, 5)});
    steady.add_row({"phase right [rad]", cell(s.edge[0].phase_mean_rad, 5), "", cell(s.predicted_phase_rad[0], 5)});
    steady.add_row({"phase left [rad]", "", cell(s.edge[1].phase_mean_rad, 5), cell(std::fmod(s.predicted_phase_rad[1] + 8 * kPi, 2 * kPi), 5)});
    steady.add_row({"Vr [m/s]", cell(s.edge[0].Vr_mean, 4), cell(s.edge[1].Vr_mean, 4), cell(s.predicted_Vr, 4)});
    steady.add_row({"Vn [m/s]", cell(s.edge[0].Vn_mean, 5), cell(s.edge[1].Vn_mean, 5), cell(s.predicted_Vn, 5)});
    steady.add_row({"R [m]", cell(s.edge[0].R_mean, 5), cell(s.edge[1].R_mean, 5), cell(s.predicted_R, 5)});
    out += steady.to_string();
  }
  if (r.jacobian) {
    const JacobianComparison& c = *r.jacobian;
    out.append("\nreturn map (6.63): eigenvalues of the Jacobian\n");
    report::TextTable eig({"#", "physics (least squares)", "exact planar (least squares)", "map B~ (analytic)"});
    for (std::size_t i = 0; i < 4; ++i) {
      const auto text = [i](const analytic::Spectrum& s, bool ok) {
        return ok && i < s.eigenvalues.size() ? eigenvalue_text(s.eigenvalues[i]) : std::string("-");
      };
      eig.add_row({std::to_string(i + 1), text(c.physics.spectrum, c.physics.ok), text(c.planar.spectrum, c.planar.ok),
                   text(c.analytic, true)});
    }
    eig.add_row({"radius", c.physics.ok ? cell(c.physics.spectrum.spectral_radius, 5) : "-",
                 c.planar.ok ? cell(c.planar.spectrum.spectral_radius, 5) : "-", cell(c.analytic.spectral_radius, 5)});
    eig.add_row({"fixed-point residual", c.physics.ok ? cell(c.physics.residual, 2) : "-",
                 c.planar.ok ? cell(c.planar.residual, 2) : "-", "0"});
    out += eig.to_string();
  }
  for (const std::string& note : r.notes) out.append("note: ").append(note).append("\n");
  return out;
}

namespace {

void draw_errors(const std::filesystem::path& dir) {
  report::GnuplotFigure figure;
  figure.title = "One-step prediction errors against the physics: |predicted - physics|";
  figure.x_label = "impact k";
  figure.y_label = "|error|: time [s], velocity after [m/s]";
  figure.settings = {"set logscale y", "set format y '10^{%L}'"};
  figure.plot_command =
      "plot 'compare.csv' skip 1 using 1:(abs($6) > 0 ? abs($6) : 1e-17) with points pt 7 ps 0.6 lc rgb '#1f77b4' "
      "title 'exact planar', \\\n     'compare.csv' skip 1 using 1:(abs($11)) with points pt 5 ps 0.6 lc rgb "
      "'#d62728' title 'map B~ (6.60)', \\\n     'compare.csv' skip 1 using 1:(abs($14)) with lines lc rgb "
      "'#d62728' dt 2 title 'map: |v after| [m/s]', \\\n     'compare.csv' skip 1 using 1:($9 > 0 ? $9 : 1e-17) "
      "with lines lc rgb '#1f77b4' dt 2 title 'planar: |v after| [m/s]'";
  report::render_figure(figure, dir, "one_step_errors");
}

void draw_eigenvalues(const std::filesystem::path& dir) {
  report::GnuplotFigure figure;
  figure.title = "Return map (6.63): eigenvalues, physics against the analytic map";
  figure.x_label = "Re";
  figure.y_label = "Im";
  figure.width_px = 760;
  figure.height_px = 620;
  figure.settings = {"set size ratio -1", "set parametric", "set trange [0:2*pi]", "set xrange [-1.6:1.6]",
                     "set yrange [-1.6:1.6]"};
  figure.plot_command =
      "plot cos(t), sin(t) with lines lc rgb 'gray' title 'unit circle', \\\n"
      "     'eigenvalues.csv' skip 1 using (strcol(1) eq 'physics' ? $2 : 1/0):3 with points pt 7 ps 1.6 lc rgb "
      "'#1f77b4' title 'physics (least squares)', \\\n"
      "     'eigenvalues.csv' skip 1 using (strcol(1) eq 'exact-planar' ? $2 : 1/0):3 with points pt 6 ps 2.2 lc "
      "rgb '#2ca02c' title 'exact planar', \\\n"
      "     'eigenvalues.csv' skip 1 using (strcol(1) eq 'map' ? $2 : 1/0):3 with points pt 2 ps 1.6 lc rgb "
      "'#d62728' title 'map B~ (analytic)'";
  report::render_figure(figure, dir, "eigenvalues");
}

}  // namespace

void write_compare_directory(const CompareResult& result, const std::filesystem::path& directory, bool figures) {
  report::ensure_directory(directory);
  report::write_file_atomically(directory / "compare.json", compare_json(result).dump(2) + "\n");
  report::write_file_atomically(directory / "compare.csv", compare_csv(result));
  report::write_file_atomically(directory / "eigenvalues.csv", eigenvalues_csv(result));
  if (!figures) return;
  if (!result.impacts.empty()) draw_errors(directory);
  if (result.jacobian) draw_eigenvalues(directory);
}

}  // namespace wiper::compare
