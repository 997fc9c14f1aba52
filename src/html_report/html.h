#pragma once
// The few pieces of HTML the report's pages are made of: escaped text, and
// numbers written the same way everywhere (the Chromium test reads them back
// and compares them with the directory's JSON).

#include <string>
#include <string_view>

namespace wiper::html_report {

// Text safe inside an element or a double-quoted attribute.
std::string escape(std::string_view text);
// Text safe inside <script type="application/json">: no "</" can end the element.
std::string escape_script(std::string_view text);

// A figure as the page shows it: `digits` significant digits (printf %.*g),
// "n/a" for NaN.
std::string display_number(double value, int digits = 6);
// The shortest form that reads back to the same double ("null" for NaN): the
// exact value, for data-value attributes.
std::string exact_number(double value);

// <tag attributes>content</tag>; `attributes` is written as given.
std::string element(std::string_view tag, std::string_view content, std::string_view attributes = {});

}  // namespace wiper::html_report
