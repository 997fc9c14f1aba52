#pragma once
// Finished cells on disk: DIR/cells/<index>.json, one file per cell, each
// written to a temporary name and renamed (report/atomic_file.h), so that a
// file under its final name is always complete. A killed sweep leaves only
// whole cells, and a restarted one skips exactly those.

#include <filesystem>
#include <optional>

#include "analysis/sweep/cell_result.h"

namespace wiper::sweep {

std::filesystem::path cells_directory(const std::filesystem::path& out_dir);
std::filesystem::path cell_path(const std::filesystem::path& out_dir, int index);

// Throws report::OutputError naming the file.
void write_cell(const std::filesystem::path& out_dir, const CellResult& cell);

// The record of cell `index`, or nullopt when there is none or it cannot be
// read as one (it is then run again).
std::optional<CellResult> read_cell(const std::filesystem::path& out_dir, int index);

// The record of `cell` if it is finished: present, and of the same index and
// hash (a record of another scenario, from an edited sweep file, is stale).
std::optional<CellResult> finished_cell(const std::filesystem::path& out_dir, const PlannedCell& cell);

}  // namespace wiper::sweep
