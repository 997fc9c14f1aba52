#pragma once
// `wiper validate FILE...`: loads each scenario file exactly as a run would
// (includes, --set overrides, every strict check of docs/scenarios.md) and
// runs nothing. Prints "FILE: ok" or the file's error (file:line:column, key,
// expectation) per file, on standard output; --json prints the same as JSON.
// Exit code 0 when every file is valid, 2 (invalid input) otherwise.
//   --set key.path=value   overrides applied to every file (repeatable)
//   --runnable             also refuse what is valid but cannot run yet
//                          (the physics backend, a plugin that does not load)

#include <CLI/CLI.hpp>
#include <functional>

namespace wiper::cli {

// Registers `validate` on `parent`; when it is the subcommand given, it
// stores its action in `action` (called after parsing; returns the exit code).
void register_validate_command(CLI::App& parent, std::function<int()>& action);

}  // namespace wiper::cli
