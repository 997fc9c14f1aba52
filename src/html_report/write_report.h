#pragma once
// `wiper report DIR`: finds what kind of directory DIR is (a run, a compare
// or a sweep: docs/report.md), reads it, and writes DIR/report.html, one
// self-contained page that works from file:// without a network.
//
// Everything is read and checked before anything is written: a malformed
// file is a ReportInputError naming the file and the line, and the page
// appears under its final name only when complete (report/atomic_file.h), so
// a refused directory keeps its previous report, if any, untouched.

#include <filesystem>
#include <string>

#include "html_report/report_options.h"

namespace wiper::html_report {

enum class DirectoryKind { kRun, kCompare, kSweep };
std::string to_string(DirectoryKind kind);

// Throws ReportInputError when `dir` is none of the three.
DirectoryKind directory_kind(const std::filesystem::path& dir);

// The page's HTML (nothing written).
std::string report_html(const std::filesystem::path& dir, const ReportOptions& options = {});

struct WrittenReport {
  std::filesystem::path path;
  DirectoryKind kind = DirectoryKind::kRun;
  size_t bytes = 0;
};
// Writes DIR/report.html. Throws ReportInputError (bad input) or
// report::OutputError (the page could not be written).
WrittenReport write_report(const std::filesystem::path& dir, const ReportOptions& options = {});

}  // namespace wiper::html_report
