#include "cli/report_command.h"

#include <iostream>
#include <memory>

#include "cli/exit_codes.h"
#include "html_report/write_report.h"

namespace wiper::cli {

namespace {

struct ReportRequest {
  std::filesystem::path dir;
  std::filesystem::path video;
};

std::string written_line(const html_report::WrittenReport& written) {
  return "report (" + html_report::to_string(written.kind) + "): " + written.path.string() + " (" +
         std::to_string((written.bytes + 512) / 1024) + " kB)\n";
}

}  // namespace

std::string write_directory_report(const std::filesystem::path& dir, const std::filesystem::path& video) {
  html_report::ReportOptions options;
  options.video = video;
  return written_line(html_report::write_report(dir, options));
}

void register_report_command(CLI::App& parent, std::function<int()>& action) {
  auto request = std::make_shared<ReportRequest>();
  CLI::App* command = parent.add_subcommand(
      "report", "Write DIR/report.html: one offline page for a run, compare or sweep directory (docs/report.md)");
  command->add_option("dir", request->dir, "a directory written by wiper run, compare or sweep")->required();
  command->add_option("--video", request->video, "a run's video, when it is not DIR/video.mp4")
      ->check(CLI::ExistingFile);
  command->callback([&action, request] {
    action = [request] {
      std::cout << write_directory_report(request->dir, request->video);
      return kExitOk;
    };
  });
}

}  // namespace wiper::cli
