// Figures by gnuplot: each figure is a script kept beside its PNG and SVG, reading data
// files kept beside it too, so a user can restyle it and run `gnuplot NAME.gp` again.
#ifndef HRIBENCH_PLOT_GNUPLOT_H_
#define HRIBENCH_PLOT_GNUPLOT_H_

#include <filesystem>
#include <string>

namespace hribench::plot {

/// Size of a figure in pixels (PNG) and points (SVG). The default, 640x480 at 11 pt text,
/// stays readable when scaled to one column of a two-column paper (about 3.5 in).
struct FigureSize {
  int width_px = 640;
  int height_px = 480;
  int font_pt = 11;
};

/// What draw_figure left on disk.
struct FigureFiles {
  std::filesystem::path script;  ///< STEM.gp, always written.
  std::filesystem::path png;     ///< STEM.png, when drawn.
  std::filesystem::path svg;     ///< STEM.svg, when drawn.
  bool drawn = false;            ///< gnuplot ran and wrote both images.
  std::string problem;           ///< Why not, when not drawn.
};

/// Whether a gnuplot that can write PNG (pngcairo) and SVG is on PATH.
bool gnuplot_available();

/// Writes STEM.gp: a preamble that picks the terminal (PNG, or SVG with `-e "fmt='svg'"`)
/// and output file, then `body`, which should only style and plot (data paths relative
/// to the script's folder). Runs gnuplot twice in that folder, for STEM.png and STEM.svg.
/// A missing gnuplot is no error: the script is kept and `problem` says why. A gnuplot that
/// fails or leaves an image incomplete (checked: a PNG up to its IEND chunk, an SVG up to
/// `</svg>`; a full disk cuts them short while gnuplot exits 0) throws std::runtime_error
/// with gnuplot's message, after removing both images, so no command reports a figure it
/// did not draw. Writing the script throws as io::write_file_atomic does.
FigureFiles draw_figure(const std::filesystem::path& stem, const std::string& body,
                        const FigureSize& size = {});

}  // namespace hribench::plot

#endif  // HRIBENCH_PLOT_GNUPLOT_H_
