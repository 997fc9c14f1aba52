#include "core/file_error.h"

#include <utility>

namespace wiper {

namespace {
std::string compose(const std::string& file, int line, const std::string& problem, const std::string& expected) {
  std::string message = file;
  if (line > 0) message.append(":").append(std::to_string(line));
  message.append(": ").append(problem);
  if (!expected.empty()) message.append("; expected ").append(expected);
  return message;
}
}  // namespace

FileError::FileError(std::string file, int line, std::string problem, std::string expected)
    : ParameterError(file, problem, expected),
      file_(std::move(file)),
      line_(line),
      message_(compose(file_, line_, problem, expected)) {}

}  // namespace wiper
