#pragma once
// The report of a compare directory (`wiper compare`, docs/compare.md): the
// one-step errors of the exact planar model and the map B~ side by side, the
// steady state against the orbit's fixed point, the return map's eigenvalues
// (physics, exact planar model, map), the notes, the plots and the scenario.

#include <filesystem>
#include <string>

#include "html_report/page.h"

namespace wiper::html_report {

Page compare_page(const std::filesystem::path& dir, const std::string& display_dir);

}  // namespace wiper::html_report
