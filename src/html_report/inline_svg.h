#pragma once
// A plot's SVG file made fit to sit inside the page: the XML prolog and any
// doctype dropped, every id (and every reference to one) prefixed so that two
// plots' definitions (gnuplot names its point shapes gpPt0, gpPt1... in every
// file) cannot clash, and scripts removed (the page runs only its own).

#include <filesystem>
#include <string>

namespace wiper::html_report {

// `svg`: the file's text; `prefix`: unique in the page. Throws
// ReportInputError naming `display` when the text holds no <svg element.
std::string inline_svg(const std::string& svg, const std::string& prefix, const std::string& display);

// Reads `path` and inlines it, wrapped in a <figure> captioned with the file's name.
std::string svg_figure(const std::filesystem::path& path, const std::string& display, const std::string& prefix);

}  // namespace wiper::html_report
