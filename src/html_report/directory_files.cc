#include "html_report/directory_files.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "html_report/html.h"
#include "html_report/inline_svg.h"
#include "html_report/input_error.h"

namespace wiper::html_report {

namespace fs = std::filesystem;

namespace {
std::vector<fs::path> files_of(const fs::path& dir, const std::string& extension) {
  std::vector<fs::path> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && (extension.empty() || entry.path().extension() == extension))
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string percent_encoded(const std::string& segment) {
  std::string out;
  for (const unsigned char c : segment) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~') {
      out += static_cast<char>(c);
    } else {
      char buffer[4];
      std::snprintf(buffer, sizeof buffer, "%%%02X", c);
      out += buffer;
    }
  }
  return out;
}
}  // namespace

bool has_plots(const fs::path& dir) { return !files_of(dir, ".svg").empty(); }

std::string plots_html(const fs::path& dir, const std::string& display_dir) {
  std::string html = "<div class=\"plots\">";
  int index = 0;
  for (const fs::path& svg : files_of(dir, ".svg"))
    html += svg_figure(svg, (fs::path(display_dir) / svg.filename()).string(), "plot" + std::to_string(++index));
  return html + "</div>";
}

std::string text_file_html(const fs::path& path, const std::string& display) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw ReportInputError(display, 0, "cannot be read", "a text file");
  std::stringstream buffer;
  buffer << file.rdbuf();
  return element("pre", escape(buffer.str()), "class=\"file\"");
}

std::string file_list_html(const fs::path& dir) {
  std::string html = "<ul class=\"files\">";
  for (const fs::path& file : files_of(dir, "")) {
    const std::string name = file.filename().string();
    if (name == "report.html" || name.find(".partial.") != std::string::npos) continue;
    html += "<li><a href=\"" + escape(percent_encoded(name)) + "\">" + escape(name) + "</a></li>";
  }
  return html + "</ul>";
}

std::string relative_url(const fs::path& target, const fs::path& from_dir) {
  const fs::path relative = fs::absolute(target).lexically_normal().lexically_relative(fs::absolute(from_dir).lexically_normal());
  std::string url;
  for (const fs::path& segment : relative) {
    if (!url.empty()) url += '/';
    url += percent_encoded(segment.string());
  }
  return url;
}

}  // namespace wiper::html_report
