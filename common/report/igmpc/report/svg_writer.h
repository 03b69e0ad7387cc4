// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace igmpc::report {

/// Fonts of every figure: DejaVu Sans is what Debian renders; the rest are fall-backs.
inline constexpr std::string_view kFontFamily = "DejaVu Sans, Helvetica, Arial, sans-serif";

/// Estimated width [px] of `text` at `font_size` [px] in kFontFamily: 0.6 em per character,
/// slightly more than DejaVu Sans's average, so boxes sized with it do not overflow.
double estimatedTextWidth(std::string_view text, double font_size);

/// ` name="value"` with `value` escaped: the only way user text enters an attribute.
std::string attribute(std::string_view name, std::string_view value);

/// Builds the markup of one standalone SVG figure (also valid inline in HTML). Geometry goes in
/// as numbers and is printed with at most 2 decimals; text content is always escaped; the
/// `attributes` arguments are fixed presentation attributes written by this layer (use
/// attribute() for anything that comes from data). Element ids are made unique per figure
/// content, so several figures can share one HTML page.
/// One piece of SvgWriter::arcPath(), in pixels: a move to (x, y) that starts a sub-path, or a
/// line or circular arc from the current point to (x, y).
struct PathSegment {
  double x = 0.0, y = 0.0;  ///< The end point [px].
  bool move = false;        ///< Start a new sub-path at (x, y) (the first segment must).
  /// Radius of the arc [px]; not finite (the default) draws a straight line.
  double radius = std::numeric_limits<double>::infinity();
  bool clockwise = false;  ///< The arc turns clockwise on screen (SVG's sweep flag).
  bool large_arc = false;  ///< The arc spans more than half its circle.
};

class SvgWriter {
 public:
  /// Starts a figure of width x height pixels with a white background; `css_class` names the
  /// figure kind (e.g. "path-figure"), `title` becomes the SVG <title> (tooltip, accessibility).
  SvgWriter(double width, double height, std::string_view css_class, std::string_view title);

  void line(double x1, double y1, double x2, double y2, std::string_view attributes);
  void rect(double x, double y, double width, double height, std::string_view attributes);
  void circle(double cx, double cy, double r, std::string_view attributes);
  /// An ellipse of semi-axes rx, ry [px] rotated by `degrees` clockwise on screen.
  void ellipse(double cx, double cy, double rx, double ry, double degrees,
               std::string_view attributes);
  /// A polyline through `points` as a <path> "M x y L x y ...".
  void path(const std::vector<std::pair<double, double>>& points, std::string_view attributes);
  /// Several polylines in one <path> (a line broken where data is missing).
  void multiPath(const std::vector<std::vector<std::pair<double, double>>>& polylines,
                 std::string_view attributes);
  /// A <path> of lines and circular arcs ("M x y A r r 0 large sweep x y L x y ...").
  void arcPath(const std::vector<PathSegment>& segments, std::string_view attributes);
  void polygon(const std::vector<std::pair<double, double>>& points, std::string_view attributes);
  /// `text` (escaped) at (x, y); anchor is "start", "middle" or "end".
  void text(double x, double y, std::string_view text, double font_size, std::string_view anchor,
            std::string_view attributes = {});
  /// Text rotated by -90 degrees about (x, y), for a vertical axis label.
  void verticalText(double x, double y, std::string_view text, double font_size);

  void openGroup(std::string_view attributes);
  void closeGroup();
  /// Opens a group that clips its content to the rectangle; close it with closeGroup().
  void openClippedGroup(double x, double y, double width, double height);

  /// Raw markup written by this layer (e.g. a <defs> block). Never pass data through it.
  void raw(std::string_view markup);

  /// The finished <svg> element. The writer must not be used afterwards.
  std::string finish();

 private:
  std::string body_;
  int open_groups_ = 0;
  int clip_count_ = 0;
};

/// Marker shapes distinguishable in black and white, in the order series use them.
enum class MarkerShape { kCircle, kSquare, kTriangle, kDiamond, kCross, kDot };

/// Draws a marker of `size` [px] (about its width) centred at (x, y).
void drawMarker(SvgWriter& svg, MarkerShape shape, double x, double y, double size,
                std::string_view colour, bool filled);

/// One legend row: a symbol, then the label.
struct LegendEntry {
  std::string label{};
  std::string colour = "#000000";
  bool line = false;    ///< Draw a line sample (with `dash` if not empty).
  std::string dash;     ///< stroke-dasharray of the line or outline, e.g. "6 4".
  bool marker = false;  ///< Draw `shape` (on top of the line if both).
  MarkerShape shape = MarkerShape::kCircle;
  bool filled = true;
  bool ellipse = false;  ///< Draw a small tilted ellipse outline (uncertainty).
  bool circle = false;   ///< Draw a circle outline (zone).
  bool box = false;      ///< Draw a square outline (area).
  bool tick = false;     ///< Draw a short tick across the line sample (a time mark on a path).
};

/// Height [px] drawLegend() needs for `entries`.
double legendHeight(const std::vector<LegendEntry>& entries);
/// Width [px] drawLegend() needs for `entries` (labels are cut to `max_label_characters`).
double legendWidth(const std::vector<LegendEntry>& entries, int max_label_characters = 28);
/// Draws a framed legend with its top-left corner at (x, y).
void drawLegend(SvgWriter& svg, const std::vector<LegendEntry>& entries, double x, double y,
                int max_label_characters = 28);

/// A colour-blind-safe palette (Okabe and Ito), without yellow, which is unreadable on white.
const std::vector<std::string>& seriesPalette();

}  // namespace igmpc::report
