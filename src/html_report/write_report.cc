#include "html_report/write_report.h"

#include "html_report/compare_report.h"
#include "html_report/input_error.h"
#include "html_report/page.h"
#include "html_report/run_report.h"
#include "html_report/sweep_report.h"
#include "report/atomic_file.h"

namespace wiper::html_report {

namespace fs = std::filesystem;

std::string to_string(DirectoryKind kind) {
  switch (kind) {
    case DirectoryKind::kRun: return "run";
    case DirectoryKind::kCompare: return "compare";
    case DirectoryKind::kSweep: return "sweep";
  }
  return "run";
}

DirectoryKind directory_kind(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw ReportInputError(dir.string(), 0, "not a directory", "a run, compare or sweep directory");
  // A compare directory also holds scenario.yaml: ask for compare.json first.
  if (fs::exists(dir / "compare.json")) return DirectoryKind::kCompare;
  if (fs::exists(dir / "sweep.json")) return DirectoryKind::kSweep;
  if (is_run_directory(dir)) return DirectoryKind::kRun;
  throw ReportInputError(dir.string(), 0, "neither a run, a compare nor a sweep directory",
                         "scenario.yaml (wiper run), "
                         "compare.json (wiper compare) or sweep.json (wiper sweep)");
}

std::string report_html(const fs::path& dir, const ReportOptions& options) {
  const std::string display = dir.string();
  switch (directory_kind(dir)) {
    case DirectoryKind::kRun: return render_page(run_page(dir, display, options));
    case DirectoryKind::kCompare: return render_page(compare_page(dir, display));
    case DirectoryKind::kSweep: return render_page(sweep_page(dir, display));
  }
  return {};
}

WrittenReport write_report(const fs::path& dir, const ReportOptions& options) {
  WrittenReport written;
  written.kind = directory_kind(dir);
  const std::string html = report_html(dir, options);
  written.path = dir / "report.html";
  written.bytes = html.size();
  report::write_file_atomically(written.path, html);
  return written;
}

}  // namespace wiper::html_report
