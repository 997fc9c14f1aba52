#include "cli/validate_command.h"

#include <iostream>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/exit_codes.h"
#include "scenario/loader.h"

namespace wiper::cli {

namespace {

struct ValidateOptions {
  std::vector<std::string> files;
  std::vector<std::string> overrides;
  bool runnable = false;
  bool json = false;
};

struct Verdict {
  std::string file;
  std::optional<scenario::ScenarioError> error;  // empty: the file is valid
};

nlohmann::json to_json(const Verdict& verdict) {
  nlohmann::json entry = {{"file", verdict.file}, {"ok", !verdict.error}};
  if (!verdict.error) return entry;
  const scenario::ScenarioError& error = *verdict.error;
  entry["error"] = {{"message", error.what()},
                    {"source", error.where().file},
                    {"line", error.where().line},
                    {"column", error.where().column},
                    {"key", error.key_path()},
                    {"problem", error.problem()},
                    {"expected", error.expected()},
                    {"suggestion", error.suggestion()}};
  return entry;
}

int run_validate(const ValidateOptions& options, std::ostream& out) {
  std::vector<Verdict> verdicts;
  bool all_valid = true;
  for (const std::string& file : options.files) {
    Verdict verdict{file, std::nullopt};
    try {
      scenario::load_scenario(file, {options.overrides, options.runnable});
    } catch (const scenario::ScenarioError& error) {
      verdict.error = error;
      all_valid = false;
    }
    verdicts.push_back(std::move(verdict));
  }
  if (options.json) {
    nlohmann::json files = nlohmann::json::array();
    for (const Verdict& verdict : verdicts) files.push_back(to_json(verdict));
    out << nlohmann::json{{"valid", all_valid}, {"files", files}}.dump(2) << "\n";
  } else {
    for (const Verdict& verdict : verdicts)
      out << (verdict.error ? std::string(verdict.error->what()) : verdict.file + ": ok") << "\n";
  }
  return all_valid ? kExitOk : kExitInvalidInput;
}

}  // namespace

void register_validate_command(CLI::App& parent, std::function<int()>& action) {
  auto options = std::make_shared<ValidateOptions>();
  CLI::App* validate = parent.add_subcommand(
      "validate", "Check scenario files (docs/scenarios.md) without running anything");
  validate->add_option("files", options->files, "scenario files (YAML)")->required();
  validate->add_option("--set", options->overrides,
                       "override a key of every file: key.path=value (repeatable)")
      ->allow_extra_args(false);
  validate->add_flag("--runnable", options->runnable,
                     "also refuse what is valid but cannot run yet (the physics backend)");
  validate->add_flag("--json", options->json, "print machine-readable JSON instead of text");
  validate->callback([&action, options] {
    action = [options] { return run_validate(*options, std::cout); };
  });
}

}  // namespace wiper::cli
