#include "report/gnuplot_figure.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "report/atomic_file.h"

namespace wiper::report {

namespace {

std::string quote(const std::string& text) {
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\\\"") : std::string(1, c);
  return quoted + "\"";
}

std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string script_for(const GnuplotFigure& figure, const std::string& terminal,
                       const std::string& output) {
  std::string script = "set terminal " + terminal + " size " + std::to_string(figure.width_px) +
                       "," + std::to_string(figure.height_px) + " font \"Sans,11\"\n";
  script += "set output " + quote(output) + "\n";
  script += "set datafile separator \",\"\n";
  script += "set title " + quote(figure.title) + "\n";
  script += "set xlabel " + quote(figure.x_label) + "\n";
  script += "set ylabel " + quote(figure.y_label) + "\n";
  script += "set grid\nset key outside right top\n";
  for (const std::string& line : figure.settings) script += line + "\n";
  script += figure.plot_command + "\n";
  return script;
}

}  // namespace

void render_figure(const GnuplotFigure& figure, const std::filesystem::path& directory,
                   const std::string& stem) {
  const auto script = [&](const std::string& suffix) {
    return script_for(figure, "pngcairo noenhanced", stem + ".png" + suffix) + "\n" +
           script_for(figure, "svg noenhanced", stem + ".svg" + suffix);
  };
  // The kept script renders both images under their names, so that editing
  // it and re-running gnuplot reproduces the pair; the run itself renders to
  // temporary names and renames, so an image under its final name is whole.
  write_file_atomically(directory / (stem + ".gp"), script(""));
  const std::string render_script = stem + ".gp.render";
  write_file_atomically(directory / render_script, script(".partial"));
  const std::string command = "cd " + shell_quote(directory.string()) + " && gnuplot " +
                              shell_quote(render_script) + " 2>&1";
  std::FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) throw OutputError("cannot start gnuplot");
  std::string messages;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe)) messages += buffer;
  const int status = pclose(pipe);
  std::error_code ignored;
  std::filesystem::remove(directory / render_script, ignored);
  const std::vector<std::string> images = {stem + ".png", stem + ".svg"};
  if (status != 0) {
    for (const std::string& image : images) std::filesystem::remove(directory / (image + ".partial"), ignored);
    throw OutputError("gnuplot failed on " + (directory / (stem + ".gp")).string() +
                      (messages.empty() ? std::string(" (is gnuplot installed? scripts/setup.sh "
                                                      "installs it)")
                                        : ": " + messages));
  }
  for (const std::string& image : images) {
    std::error_code error;
    std::filesystem::rename(directory / (image + ".partial"), directory / image, error);
    if (error) throw OutputError("cannot write " + (directory / image).string() + ": rename: " + error.message());
  }
}

}  // namespace wiper::report
