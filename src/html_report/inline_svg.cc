#include "html_report/inline_svg.h"

#include <fstream>
#include <sstream>

#include "html_report/html.h"
#include "html_report/input_error.h"

namespace wiper::html_report {

namespace {

void replace_all(std::string& text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
}

void remove_scripts(std::string& text) {
  for (size_t at = text.find("<script"); at != std::string::npos; at = text.find("<script", at)) {
    const size_t close = text.find('>', at);
    if (close == std::string::npos) {
      text.erase(at);
      return;
    }
    size_t end = close + 1;
    if (text[close - 1] != '/') {
      const size_t closing = text.find("</script>", close);
      end = closing == std::string::npos ? text.size() : closing + 9;
    }
    text.erase(at, end - at);
  }
}

}  // namespace

std::string inline_svg(const std::string& svg, const std::string& prefix, const std::string& display) {
  const size_t start = svg.find("<svg");
  if (start == std::string::npos) throw ReportInputError(display, 0, "no <svg> element", "an SVG image");
  std::string text = svg.substr(start);
  remove_scripts(text);
  for (const char quote : {'\'', '"'}) {
    const std::string q(1, quote);
    replace_all(text, "id=" + q, "id=" + q + prefix + "-");
    replace_all(text, "href=" + q + "#", "href=" + q + "#" + prefix + "-");
  }
  replace_all(text, "url(#", "url(#" + prefix + "-");
  return text;
}

std::string svg_figure(const std::filesystem::path& path, const std::string& display, const std::string& prefix) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw ReportInputError(display, 0, "cannot be read", "an SVG image");
  std::stringstream buffer;
  buffer << file.rdbuf();
  return "<figure class=\"plot\">" + inline_svg(buffer.str(), prefix, display) +
         element("figcaption", escape(path.filename().string())) + "</figure>";
}

}  // namespace wiper::html_report
