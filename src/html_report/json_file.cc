#include "html_report/json_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "html_report/input_error.h"

namespace wiper::html_report {

namespace {
std::string last_key(std::string_view key_path) {
  const size_t dot = key_path.rfind('.');
  return std::string(dot == std::string_view::npos ? key_path : key_path.substr(dot + 1));
}
}  // namespace

int line_at(std::string_view text, size_t offset) {
  offset = std::min(offset, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

JsonFile::JsonFile(const std::filesystem::path& path, std::string display) : display_(std::move(display)) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw ReportInputError(display_, 0, "cannot be read", "a JSON file");
  std::stringstream buffer;
  buffer << file.rdbuf();
  content_ = buffer.str();
  try {
    root_ = nlohmann::json::parse(content_);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is 1-based: the character where parsing stopped.
    throw ReportInputError(display_, line_at(content_, e.byte > 0 ? e.byte - 1 : 0), "not valid JSON",
                           "a JSON document (" + std::string(e.what()) + ")");
  }
  if (!root_.is_object()) throw ReportInputError(display_, 1, "not a JSON object", "an object {...}");
}

const nlohmann::json* JsonFile::find(std::string_view key_path) const {
  const nlohmann::json* node = &root_;
  size_t start = 0;
  while (start <= key_path.size()) {
    const size_t dot = key_path.find('.', start);
    const std::string key(key_path.substr(start, dot == std::string_view::npos ? std::string_view::npos : dot - start));
    if (node->is_array()) {
      // A numeric segment indexes an array ("position_mean_m.0").
      size_t index = 0;
      const auto [ptr, error] = std::from_chars(key.data(), key.data() + key.size(), index);
      if (key.empty() || error != std::errc() || ptr != key.data() + key.size() || index >= node->size())
        return nullptr;
      node = &(*node)[index];
    } else {
      if (!node->is_object() || !node->contains(key)) return nullptr;
      node = &(*node)[key];
    }
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  return node;
}

int JsonFile::line_of_key(std::string_view key_path) const {
  // The deepest key of the path that is written in the file.
  std::string_view path = key_path;
  for (;;) {
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "\"" + key.
    std::string quoted(1, '"');
    quoted.append(last_key(path)).push_back('"');
    const size_t at = content_.find(quoted);
    if (at != std::string::npos) return line_at(content_, at);
    const size_t dot = path.rfind('.');
    if (dot == std::string_view::npos) return 1;
    path = path.substr(0, dot);
  }
}

void JsonFile::fail(std::string_view key_path, const std::string& problem, const std::string& expected) const {
  throw ReportInputError(display_, line_of_key(key_path), "key " + std::string(key_path) + ": " + problem, expected);
}

bool JsonFile::contains(std::string_view key_path) const { return find(key_path) != nullptr; }

const nlohmann::json& JsonFile::at(std::string_view key_path) const {
  const nlohmann::json* value = find(key_path);
  if (!value) fail(key_path, "missing", "the key in " + display_);
  return *value;
}

double JsonFile::number_or_nan(std::string_view key_path) const {
  const nlohmann::json& value = at(key_path);
  if (value.is_null()) return NAN;
  if (!value.is_number()) fail(key_path, value.dump() + " is not a number", "a number or null");
  return value.get<double>();
}

double JsonFile::number(std::string_view key_path) const {
  const nlohmann::json& value = at(key_path);
  if (!value.is_number()) fail(key_path, value.dump() + " is not a number", "a number");
  return value.get<double>();
}

std::string JsonFile::text(std::string_view key_path) const {
  const nlohmann::json& value = at(key_path);
  if (!value.is_string()) fail(key_path, value.dump() + " is not a string", "a string");
  return value.get<std::string>();
}

}  // namespace wiper::html_report
