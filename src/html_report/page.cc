#include "html_report/page.h"

#include "core/version.h"
#include "html_report/assets.h"
#include "html_report/html.h"

namespace wiper::html_report {

std::string render_page(const Page& page) {
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  // Nothing may be fetched but the files beside the page (the video, the
  // cells' records): inline styles and scripts, images as inline SVG.
  html += "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
          "style-src 'unsafe-inline'; script-src 'unsafe-inline'; img-src data:; media-src file: 'self'\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<meta name=\"generator\" content=\"wiper " + escape(kVersion) + "\">\n";
  html += element("title", escape(page.title)) + "\n";
  html += element("style", stylesheet()) + "\n</head>\n";
  html += "<body data-kind=\"" + escape(page.kind) + "\">\n<header>\n";
  html += element("h1", escape(page.title)) + "\n" + page.summary + "\n<nav>";
  for (const Section& s : page.sections)
    html += "<a href=\"#" + escape(s.id) + "\">" + escape(s.heading) + "</a> ";
  html += "</nav>\n</header>\n<main>\n";
  for (const Section& s : page.sections)
    html += "<section id=\"" + escape(s.id) + "\">\n" + element("h2", escape(s.heading)) + "\n" + s.body +
            "\n</section>\n";
  html += "</main>\n";
  if (!page.recording_json.empty()) {
    html += "<script type=\"application/json\" id=\"recording-data\">" + escape_script(page.recording_json) +
            "</script>\n";
    html += element("script", player_script()) + "\n";
  }
  html += "</body>\n</html>\n";
  return html;
}

}  // namespace wiper::html_report
