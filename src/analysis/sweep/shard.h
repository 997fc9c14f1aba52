#pragma once
// One shard of a sweep, "I/N" (1 <= I <= N): the cells whose index is I - 1
// modulo N. Dealt round-robin so that a grid's costly region is spread over
// every shard; N independent invocations (a Slurm array, GNU parallel) cover
// every cell exactly once.

#include <string>

namespace wiper::sweep {

struct Shard {
  int index = 1, count = 1;
  bool contains(int cell_index) const { return cell_index % count == index - 1; }
  bool whole() const { return count == 1; }
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

// Throws ParameterError("--shard", ...) unless `text` is I/N with 1 <= I <= N.
Shard parse_shard(const std::string& text);

}  // namespace wiper::sweep
