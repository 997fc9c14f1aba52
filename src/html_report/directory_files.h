#pragma once
// The pieces every kind of report shows from its directory: the plots (each
// SVG inline), the resolved scenario, the list of files with links, and
// relative links that work from file://.

#include <filesystem>
#include <string>
#include <vector>

namespace wiper::html_report {

// The directory's *.svg files, sorted by name, as inline figures.
std::string plots_html(const std::filesystem::path& dir, const std::string& display_dir);
bool has_plots(const std::filesystem::path& dir);

// A text file shown whole in a <pre> (scenario.yaml).
std::string text_file_html(const std::filesystem::path& path, const std::string& display);

// Every regular file of the directory (not below it), linked.
std::string file_list_html(const std::filesystem::path& dir);

// `target` relative to `from_dir`, each path segment percent-encoded: a URL
// that works from a page in from_dir.
std::string relative_url(const std::filesystem::path& target, const std::filesystem::path& from_dir);

}  // namespace wiper::html_report
