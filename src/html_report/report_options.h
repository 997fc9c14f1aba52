#pragma once
// What `wiper report` is asked to do beyond reading the directory.

#include <filesystem>

namespace wiper::html_report {

struct ReportOptions {
  // A run's video when it is not DIR/video.mp4 (`wiper run --video FILE`);
  // the page links it by its path relative to the directory.
  std::filesystem::path video;
};

}  // namespace wiper::html_report
