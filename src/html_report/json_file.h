#pragma once
// A JSON file read for the report (nlohmann-json), with errors that name the
// file and the line: a syntax error at the line where parsing stopped, a
// missing or mistyped key at the line where the key (or its parent) is
// written.

#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace wiper::html_report {

class JsonFile {
 public:
  // Reads and parses `path`; `display` names it in errors.
  JsonFile(const std::filesystem::path& path, std::string display);

  const nlohmann::json& root() const { return root_; }
  // The value at a dotted key path ("steady_state.flight_mean_s", a number
  // indexing an array: "steady_state.position_mean_m.1"); a missing key is an
  // error.
  const nlohmann::json& at(std::string_view key_path) const;
  bool contains(std::string_view key_path) const;
  // Typed reads of at(key_path); a value of another type is an error.
  double number_or_nan(std::string_view key_path) const;  // a number, or null as NaN
  double number(std::string_view key_path) const;
  std::string text(std::string_view key_path) const;
  // Throws ReportInputError at the line where the last key of `key_path` is written.
  [[noreturn]] void fail(std::string_view key_path, const std::string& problem, const std::string& expected = {}) const;

 private:
  std::string display_;
  std::string content_;
  nlohmann::json root_;
  const nlohmann::json* find(std::string_view key_path) const;
  int line_of_key(std::string_view key_path) const;
};

// The 1-based line holding byte `offset` of `text`.
int line_at(std::string_view text, size_t offset);

}  // namespace wiper::html_report
