// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <limits>

namespace igmpc::report {

/// An axis-aligned box in world coordinates [m] that grows to contain what is drawn.
struct PlotBounds {
  double min_x = std::numeric_limits<double>::infinity();
  double min_y = std::numeric_limits<double>::infinity();
  double max_x = -std::numeric_limits<double>::infinity();
  double max_y = -std::numeric_limits<double>::infinity();

  /// True until a finite point was included.
  bool empty() const { return !(min_x <= max_x && min_y <= max_y); }
  double width() const { return empty() ? 0.0 : max_x - min_x; }
  double height() const { return empty() ? 0.0 : max_y - min_y; }
  double centreX() const { return 0.5 * (min_x + max_x); }
  double centreY() const { return 0.5 * (min_y + max_y); }

  /// Grows to contain (x, y); non-finite points are ignored.
  void include(double x, double y);
  /// Grows to contain the disc of `radius` [m] around (x, y).
  void includeDisc(double x, double y, double radius);
  void include(const PlotBounds& other);
  bool contains(double x, double y) const;
  bool contains(const PlotBounds& other) const;

  /// This box grown on every side by `fraction` of its larger side, and by at least `minimum`
  /// [m]. An empty box becomes the square of side 2 * minimum around the origin.
  PlotBounds padded(double fraction, double minimum) const;
};

/// Maps world coordinates [m] to pixels with one scale for both axes (the paper's top views keep
/// the aspect ratio), y up in the world and down on screen. The visible world range is `bounds`
/// centred and widened along one axis if the plot would otherwise be narrower or flatter than
/// the minimum size.
class EqualAspectView {
 public:
  /// Fits `bounds` (non-empty, positive width and height) into a plot of at most max_width x
  /// max_height and at least min_width x min_height pixels. Throws InvalidArgument otherwise.
  EqualAspectView(const PlotBounds& bounds, double min_width, double max_width, double min_height,
                  double max_height);

  double pixelX(double x) const { return (x - visible_.min_x) * scale_; }
  double pixelY(double y) const { return (visible_.max_y - y) * scale_; }
  /// A world length [m] in pixels.
  double pixels(double metres) const { return metres * scale_; }
  double width() const { return width_; }    ///< Plot width [px].
  double height() const { return height_; }  ///< Plot height [px].
  double scale() const { return scale_; }    ///< [px/m].
  /// The world range the plot shows (contains the fitted bounds).
  const PlotBounds& visible() const { return visible_; }

 private:
  PlotBounds visible_;
  double scale_ = 1.0;
  double width_ = 0.0;
  double height_ = 0.0;
};

}  // namespace igmpc::report
