#pragma once
// The wiper program's exit codes, the same for every subcommand.
namespace wiper::cli {
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;       // an output could not be written, a tool failed
inline constexpr int kExitInvalidInput = 2;  // a parameter or option was refused; nothing ran
inline constexpr int kExitPuckLost = 3;      // the run ended early: the puck left the model
}  // namespace wiper::cli
