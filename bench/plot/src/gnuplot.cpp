#include "hribench/plot/gnuplot.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <utility>

#include <fmt/format.h>

#include "hribench/io/files.h"

namespace hribench::plot {
namespace {

// Runs a shell command quietly; true on exit status 0.
bool run_quiet(const std::string& command) {
  return std::system((command + " >/dev/null 2>&1").c_str()) == 0;
}

/// Runs a shell command, its stdout discarded; its exit status and the last line of its
/// stderr (gnuplot's complaint, for a message).
std::pair<int, std::string> run_capturing_stderr(const std::string& command) {
  FILE* p = ::popen((command + " 2>&1 >/dev/null").c_str(), "r");
  if (p == nullptr) return {-1, "cannot start a shell"};
  std::string text;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p) != nullptr) text += buf;
  const int status = ::pclose(p);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  const size_t nl = text.rfind('\n');
  return {status, nl == std::string::npos ? text : text.substr(nl + 1)};
}

/// Whether `path` holds a whole image: a PNG from its signature to its IEND chunk, an SVG
/// up to its closing tag. A full disk leaves them cut short, with gnuplot none the wiser.
bool is_complete_image(const std::filesystem::path& path, bool png) {
  const std::optional<std::string> bytes = io::read_file(path);
  if (!bytes) return false;
  const std::string& b = *bytes;
  if (png) {
    static const std::string kSignature = "\x89PNG\r\n\x1a\n";
    static const std::string kIend("\0\0\0\0IEND\xae\x42\x60\x82", 12);
    return b.size() >= kSignature.size() + kIend.size() && b.compare(0, 8, kSignature) == 0 &&
           b.compare(b.size() - kIend.size(), kIend.size(), kIend) == 0;
  }
  const size_t end = b.find_last_not_of(" \t\r\n");
  return end != std::string::npos && end >= 5 && b.compare(end - 5, 6, "</svg>") == 0;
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
  const auto [png_status, png_err] = run_capturing_stderr(cd + "gnuplot " + quoted(name + ".gp"));
  const auto [svg_status, svg_err] =
      run_capturing_stderr(cd + "gnuplot -e \"fmt='svg'\" " + quoted(name + ".gp"));
  const bool png = png_status == 0 && is_complete_image(out.png, true);
  const bool svg = svg_status == 0 && is_complete_image(out.svg, false);
  if (!png || !svg) {
    // never leave an image that looks drawn but is not
    std::error_code ignored;
    std::filesystem::remove(out.png, ignored);
    std::filesystem::remove(out.svg, ignored);
    const std::filesystem::path& bad = png ? out.svg : out.png;
    const int status = png ? svg_status : png_status;
    const std::string& err = png ? svg_err : png_err;
    throw std::runtime_error(
        fmt::format("cannot draw {}: {}{}; kept {}", bad.string(),
                    status == 0 ? "gnuplot wrote an incomplete image (is the disk full?)"
                                : fmt::format("gnuplot failed (status {})", status),
                    err.empty() ? "" : fmt::format(": {}", err), out.script.string()));
  }
  out.drawn = true;
  return out;
}

}  // namespace hribench::plot
