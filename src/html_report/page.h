#pragma once
// The skeleton every report page shares: one self-contained HTML document
// (style, data and script inline; no network, no external script or font),
// a title block, then sections, each with an anchor in the table of contents.

#include <string>
#include <vector>

namespace wiper::html_report {

struct Section {
  std::string id;       // the anchor
  std::string heading;  // plain text
  std::string body;     // HTML
};

struct Page {
  std::string title;    // plain text
  std::string kind;     // "run", "compare", "sweep": the body's data-kind
  std::string summary;  // HTML under the title (the outcome)
  std::vector<Section> sections;
  // With a player: the recording's data (JSON) and the player script.
  std::string recording_json;
};

std::string render_page(const Page& page);

}  // namespace wiper::html_report
