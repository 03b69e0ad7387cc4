// SPDX-License-Identifier: Apache-2.0
#include "igmpc/report/plot_bounds.h"

#include <algorithm>
#include <cmath>

#include "igmpc/core/error.h"

namespace igmpc::report {

void PlotBounds::include(double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y)) return;
  min_x = std::min(min_x, x);
  min_y = std::min(min_y, y);
  max_x = std::max(max_x, x);
  max_y = std::max(max_y, y);
}

void PlotBounds::includeDisc(double x, double y, double radius) {
  if (!std::isfinite(radius)) return;
  radius = std::abs(radius);
  include(x - radius, y - radius);
  include(x + radius, y + radius);
}

void PlotBounds::include(const PlotBounds& other) {
  if (other.empty()) return;
  include(other.min_x, other.min_y);
  include(other.max_x, other.max_y);
}

bool PlotBounds::contains(double x, double y) const {
  return x >= min_x && x <= max_x && y >= min_y && y <= max_y;
}

bool PlotBounds::contains(const PlotBounds& other) const {
  return other.empty() ||
         (contains(other.min_x, other.min_y) && contains(other.max_x, other.max_y));
}

PlotBounds PlotBounds::padded(double fraction, double minimum) const {
  if (empty()) return {-minimum, -minimum, minimum, minimum};
  const double margin = std::max(fraction * std::max(width(), height()), minimum);
  return {min_x - margin, min_y - margin, max_x + margin, max_y + margin};
}

EqualAspectView::EqualAspectView(const PlotBounds& bounds, double min_width, double max_width,
                                 double min_height, double max_height) {
  if (bounds.empty() || !(bounds.width() > 0.0) || !(bounds.height() > 0.0) ||
      !std::isfinite(bounds.width()) || !std::isfinite(bounds.height())) {
    throw InvalidArgument("EqualAspectView: bounds must be finite with positive width and height");
  }
  if (!(min_width > 0.0) || min_width > max_width || !(min_height > 0.0) ||
      min_height > max_height) {
    throw InvalidArgument(
        "EqualAspectView: expected 0 < min_width <= max_width and "
        "0 < min_height <= max_height");
  }
  scale_ = std::min(max_width / bounds.width(), max_height / bounds.height());
  width_ = std::max(bounds.width() * scale_, min_width);
  height_ = std::max(bounds.height() * scale_, min_height);
  const double half_width = 0.5 * width_ / scale_;
  const double half_height = 0.5 * height_ / scale_;
  visible_ = {bounds.centreX() - half_width, bounds.centreY() - half_height,
              bounds.centreX() + half_width, bounds.centreY() + half_height};
}

}  // namespace igmpc::report
