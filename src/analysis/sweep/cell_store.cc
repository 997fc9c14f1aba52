#include "analysis/sweep/cell_store.h"

#include <fstream>
#include <sstream>

#include "report/atomic_file.h"

namespace wiper::sweep {

namespace fs = std::filesystem;

fs::path cells_directory(const fs::path& out_dir) { return out_dir / "cells"; }

fs::path cell_path(const fs::path& out_dir, int index) {
  return cells_directory(out_dir) / (std::to_string(index) + ".json");
}

void write_cell(const fs::path& out_dir, const CellResult& cell) {
  if (!fs::is_directory(cells_directory(out_dir))) report::ensure_directory(cells_directory(out_dir));
  report::write_file_atomically(cell_path(out_dir, cell.index), to_json(cell).dump(2) + "\n");
}

std::optional<CellResult> read_cell(const fs::path& out_dir, int index) {
  std::ifstream file(cell_path(out_dir, index), std::ios::binary);
  if (!file) return std::nullopt;
  try {
    const nlohmann::json json = nlohmann::json::parse(file);
    CellResult cell = cell_from_json(json);
    if (cell.index != index) return std::nullopt;
    return cell;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

std::optional<CellResult> finished_cell(const fs::path& out_dir, const PlannedCell& cell) {
  std::optional<CellResult> record = read_cell(out_dir, cell.index);
  if (record && record->hash != cell.hash) return std::nullopt;
  return record;
}

}  // namespace wiper::sweep
