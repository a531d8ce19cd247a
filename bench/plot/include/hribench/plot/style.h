// The common look of hribench's figures: one palette (matplotlib's "tab10" hues, which stay
// apart in print and for the common colour-vision deficiencies) and the margin settings
// that the figures share. The figure scripts spell colours as gnuplot 'rgb' strings.
#ifndef HRIBENCH_PLOT_STYLE_H_
#define HRIBENCH_PLOT_STYLE_H_

#include <string>

namespace hribench::plot::style {

// the palette, as gnuplot colour strings
inline constexpr const char* kBlue = "#1f77b4";      ///< The robot; simulation.
inline constexpr const char* kOrange = "#ff7f0e";    ///< Sensor cones.
inline constexpr const char* kGreen = "#2ca02c";     ///< The safe distance; tolerance bands.
inline constexpr const char* kRed = "#d62728";       ///< The (first) person; the paper; contact.
inline constexpr const char* kPurple = "#9467bd";    ///< The second person; the arm.
inline constexpr const char* kBrown = "#8c564b";     ///< The third person.
inline constexpr const char* kPink = "#e377c2";      ///< The fourth person.
inline constexpr const char* kOlive = "#bcbd22";     ///< The fifth person.
inline constexpr const char* kCyan = "#17becf";      ///< The sixth person.
inline constexpr const char* kGrey = "#7f7f7f";      ///< Reference lines (zero, an estimate).
inline constexpr const char* kDarkGrey = "#555555";  ///< Secondary lines and their labels.
inline constexpr const char* kBlack = "#000000";
inline constexpr const char* kWhite = "#ffffff";
// the sequential blues of a coverage map, from none to many
inline constexpr const char* kLightGrey = "#eeeeee";  ///< Seen by no sensor.
inline constexpr const char* kPaleBlue = "#9ecae1";   ///< Seen by one sensor.
inline constexpr const char* kMidBlue = "#2171b5";    ///< Seen by two; coverage curves.
inline constexpr const char* kNavy = "#08306b";       ///< Seen by three.
// background bands of a clearance axis
inline constexpr const char* kUnsafeBand = "#fff3d6";   ///< Inside the safe distance.
inline constexpr const char* kContactBand = "#fbd5d5";  ///< Below zero: contact.

/// Side margins of a figure with stacked panels that share an x axis, in character
/// widths: room for the y tick labels and label on the left, a little on the right.
inline constexpr const char* kStackedSideMargins = "set lmargin 10; set rmargin 3";

/// One line that places a plot's area at fixed fractions of the screen (left, right,
/// bottom, top, each in 0..1), so that panels of a multiplot line up:
/// "set lmargin at screen L; set rmargin at screen R; set bmargin ...; set tmargin ...\n".
std::string screen_margins(double left, double right, double bottom, double top);

}  // namespace hribench::plot::style

#endif  // HRIBENCH_PLOT_STYLE_H_
