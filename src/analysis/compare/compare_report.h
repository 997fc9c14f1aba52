#pragma once
// What `wiper compare` writes (docs/compare.md): a table for the terminal,
// compare.json (everything: run, error statistics, steady state, Jacobians and
// eigenvalues), compare.csv (per impact: the one-step errors against the
// exact planar model and against the map), eigenvalues.csv, and the figures
// one_step_errors (|error| per impact, log scale) and eigenvalues (the
// return map's spectrum in the complex plane: physics, exact planar, map).

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/compare/compare.h"

namespace wiper::compare {

nlohmann::json compare_json(const CompareResult& result);
std::string compare_csv(const CompareResult& result);
std::string eigenvalues_csv(const CompareResult& result);
std::string compare_table(const CompareResult& result);

// Writes compare.json, compare.csv, eigenvalues.csv and, with `figures`, the
// plots (report::OutputError when a file cannot be written or gnuplot fails).
void write_compare_directory(const CompareResult& result, const std::filesystem::path& directory,
                             bool figures = true);

}  // namespace wiper::compare
