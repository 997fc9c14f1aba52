#include "cli/analysis_report.h"

#include <variant>

#include "report/text_table.h"

namespace wiper::cli {

using report::fixed_digits;

void add_quantity(Json& report, const std::string& name, double value, const std::string& unit,
                  const std::string& equation) {
  report["quantities"].push_back(
      {{"name", name}, {"value", value}, {"unit", unit}, {"equation", equation}});
}

void add_spectrum(Json& report, const analytic::Spectrum& spectrum) {
  Json values = Json::array();
  for (const std::complex<double>& value : spectrum.eigenvalues)
    values.push_back({{"re", value.real()}, {"im", value.imag()}, {"abs", std::abs(value)}});
  report["eigenvalues"] = values;
  report["spectral_radius"] = spectrum.spectral_radius;
  report["verdict"] = analytic::to_string(spectrum.verdict);
}

Json to_json(const analytic::AnalyticReport& report) {
  Json json{{"command", report.command}};
  if (!report.parameters.empty()) {
    json["parameters"] = Json::object();
    for (const auto& [name, value] : report.parameters)
      std::visit([&json, &name](const auto& v) { json["parameters"][name] = v; }, value);
  }
  for (const analytic::ReportQuantity& q : report.quantities)
    add_quantity(json, q.name, q.value, q.unit, q.equation);
  if (report.spectrum) add_spectrum(json, *report.spectrum);
  return json;
}

namespace {
std::string scalar_text(const Json& value) {
  if (value.is_number_float()) return fixed_digits(value.get<double>(), 8);
  if (value.is_string()) return value.get<std::string>();
  return value.dump();
}
}  // namespace

std::string render_text(const Json& report) {
  std::string text;
  if (report.contains("parameters")) {
    report::TextTable table({"parameter", "value"});
    for (const auto& [name, value] : report["parameters"].items())
      table.add_row({name, scalar_text(value)});
    text += table.to_string() + "\n";
  }
  if (report.contains("quantities")) {
    report::TextTable table({"quantity", "value", "unit", "thesis"});
    for (const Json& q : report["quantities"])
      table.add_row({q["name"].get<std::string>(), scalar_text(q["value"]),
                     q["unit"].get<std::string>(), q["equation"].get<std::string>()});
    text += table.to_string() + "\n";
  }
  if (report.contains("eigenvalues")) {
    report::TextTable table({"eigenvalue", "real", "imaginary", "modulus"});
    int index = 1;
    for (const Json& value : report["eigenvalues"])
      table.add_row({std::to_string(index++), fixed_digits(value["re"].get<double>(), 8),
                     fixed_digits(value["im"].get<double>(), 8),
                     fixed_digits(value["abs"].get<double>(), 8)});
    text += table.to_string();
    text += "verdict: " + report["verdict"].get<std::string>() + " (spectral radius " +
            scalar_text(report["spectral_radius"]) + ")\n";
  }
  if (report.contains("files")) {
    text += "\nwrote:\n";
    for (const Json& file : report["files"]) text += "  " + file.get<std::string>() + "\n";
  }
  return text;
}

}  // namespace wiper::cli
