#pragma once
// The page's style sheet and the player's script, kept as their own source
// files (report.css, player.js) and compiled in at build time
// (assets.cc.in), so the report needs nothing beside the program.

#include <string_view>

namespace wiper::html_report {

std::string_view stylesheet();
std::string_view player_script();

}  // namespace wiper::html_report
