#include "hribench/plot/gnuplot.h"

#include <cstdlib>
#include <fstream>

#include <fmt/format.h>

#include "hribench/io/files.h"

namespace hribench::plot {
namespace {

// Runs a shell command quietly; true on exit status 0.
bool run_quiet(const std::string& command) {
  return std::system((command + " >/dev/null 2>&1").c_str()) == 0;
}

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

bool gnuplot_available() {
  static const bool available =
      run_quiet("gnuplot -e \"set terminal pngcairo; set terminal svg\" </dev/null");
  return available;
}

FigureFiles draw_figure(const std::filesystem::path& stem, const std::string& body,
                        const FigureSize& size) {
  FigureFiles out;
  const std::filesystem::path dir = stem.parent_path().empty() ? "." : stem.parent_path();
  const std::string name = stem.filename().string();
  out.script = dir / (name + ".gp");
  out.png = dir / (name + ".png");
  out.svg = dir / (name + ".svg");

  const std::string preamble = fmt::format(
      "# {0}.gp: written by hribench. Redraw with `gnuplot {0}.gp` (PNG) or\n"
      "# `gnuplot -e \"fmt='svg'\" {0}.gp` (SVG), from this folder.\n"
      "if (!exists(\"fmt\")) fmt = 'png'\n"
      "if (fmt eq 'svg') {{\n"
      "  set terminal svg size {1},{2} dynamic enhanced font 'Helvetica,{3}'\n"
      "  set output '{0}.svg'\n"
      "}} else {{\n"
      "  set terminal pngcairo size {1},{2} enhanced font 'Helvetica,{3}'\n"
      "  set output '{0}.png'\n"
      "}}\n"
      "set encoding utf8\n\n",
      name, size.width_px, size.height_px, size.font_pt);
  std::filesystem::create_directories(dir);
  io::write_file_atomic(out.script, preamble + body + "\nunset output\n");

  if (!gnuplot_available()) {
    out.problem = "gnuplot (Debian package gnuplot-nox) is not installed; kept " +
                  out.script.string() + " and its data";
    return out;
  }
  const std::string cd = "cd " + quoted(dir.string()) + " && ";
  const bool png = run_quiet(cd + "gnuplot " + quoted(name + ".gp"));
  const bool svg = run_quiet(cd + "gnuplot -e \"fmt='svg'\" " + quoted(name + ".gp"));
  out.drawn = png && svg && std::filesystem::exists(out.png) && std::filesystem::exists(out.svg) &&
              std::filesystem::file_size(out.png) > 0;
  if (!out.drawn) out.problem = "gnuplot failed on " + out.script.string();
  return out;
}

}  // namespace hribench::plot
