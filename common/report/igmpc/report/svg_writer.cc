// SPDX-License-Identifier: Apache-2.0
#include "igmpc/report/svg_writer.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <initializer_list>

#include "igmpc/core/error.h"
#include "igmpc/report/number_format.h"
#include "igmpc/report/text_escaping.h"

namespace igmpc::report {
namespace {

/// Stands for the figure's id prefix until finish(); escaped text can never contain it because
/// escapeXml() replaces control characters.
constexpr std::string_view kIdPlaceholder = "\x01";

constexpr double kLegendFontSize = 12.0;
constexpr double kLegendRow = 18.0;
constexpr double kLegendPadding = 8.0;
constexpr double kLegendSymbolWidth = 28.0;

/// Appends every part to `out` (one allocation, and no `const char* + std::string` chains,
/// which trip GCC 12's -Wrestrict false positive).
void append(std::string& out, std::initializer_list<std::string_view> parts) {
  std::size_t size = out.size();
  for (std::string_view part : parts) size += part.size();
  out.reserve(size);
  for (std::string_view part : parts) out += part;
}

std::string points(const std::vector<std::pair<double, double>>& points) {
  std::string out;
  for (const auto& [x, y] : points)
    append(out, {out.empty() ? "" : " ", svgNumber(x), ",", svgNumber(y)});
  return out;
}

std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t hash = 1469598103934665603ull;
  for (char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ull;
  }
  return hash;
}

}  // namespace

double estimatedTextWidth(std::string_view text, double font_size) {
  return 0.6 * font_size * codePointCount(text);
}

std::string attribute(std::string_view name, std::string_view value) {
  std::string out;
  out.reserve(name.size() + value.size() + 4);
  out += ' ';
  out += name;
  out += "=\"";
  out += escapeXml(value);
  out += '"';
  return out;
}

SvgWriter::SvgWriter(double width, double height, std::string_view css_class,
                     std::string_view title) {
  if (!(width > 0.0) || !(height > 0.0)) {
    throw InvalidArgument("SvgWriter: width and height must be positive");
  }
  const std::string w = svgNumber(width), h = svgNumber(height);
  append(body_, {"<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"", w, "\" height=\"", h,
                 "\" viewBox=\"0 0 ", w, " ", h, "\"",
                 attribute("class", "figure " + std::string(css_class)),
                 attribute("font-family", kFontFamily), " role=\"img\">\n<title>", escapeXml(title),
                 "</title>\n"});
  rect(0, 0, width, height, "fill=\"#ffffff\"");
}

void SvgWriter::line(double x1, double y1, double x2, double y2, std::string_view attributes) {
  append(body_, {"<line x1=\"", svgNumber(x1), "\" y1=\"", svgNumber(y1), "\" x2=\"", svgNumber(x2),
                 "\" y2=\"", svgNumber(y2), "\" ", attributes, "/>\n"});
}

void SvgWriter::rect(double x, double y, double width, double height, std::string_view attributes) {
  append(body_, {"<rect x=\"", svgNumber(x), "\" y=\"", svgNumber(y), "\" width=\"",
                 svgNumber(width), "\" height=\"", svgNumber(height), "\" ", attributes, "/>\n"});
}

void SvgWriter::circle(double cx, double cy, double r, std::string_view attributes) {
  append(body_, {"<circle cx=\"", svgNumber(cx), "\" cy=\"", svgNumber(cy), "\" r=\"", svgNumber(r),
                 "\" ", attributes, "/>\n"});
}

void SvgWriter::ellipse(double cx, double cy, double rx, double ry, double degrees,
                        std::string_view attributes) {
  const std::string x = svgNumber(cx), y = svgNumber(cy);
  append(body_, {"<ellipse cx=\"", x, "\" cy=\"", y, "\" rx=\"", svgNumber(rx), "\" ry=\"",
                 svgNumber(ry), "\" transform=\"rotate(", svgNumber(degrees), " ", x, " ", y,
                 ")\" ", attributes, "/>\n"});
}

void SvgWriter::path(const std::vector<std::pair<double, double>>& points,
                     std::string_view attributes) {
  multiPath({points}, attributes);
}

void SvgWriter::multiPath(const std::vector<std::vector<std::pair<double, double>>>& polylines,
                          std::string_view attributes) {
  body_ += "<path d=\"";
  bool first = true;
  for (const auto& points : polylines) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      append(body_, {first ? "" : " ", i == 0 ? "M" : "L", svgNumber(points[i].first), " ",
                     svgNumber(points[i].second)});
      first = false;
    }
  }
  append(body_, {"\" ", attributes, "/>\n"});
}

void SvgWriter::arcPath(const std::vector<PathSegment>& segments, std::string_view attributes) {
  body_ += "<path d=\"";
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const PathSegment& segment = segments[i];
    if (i > 0) body_ += " ";
    if (segment.move || i == 0) {
      append(body_, {"M", svgNumber(segment.x), " ", svgNumber(segment.y)});
    } else if (std::isfinite(segment.radius) && segment.radius > 0.0) {
      append(body_, {"A", svgNumber(segment.radius), " ", svgNumber(segment.radius), " 0 ",
                     segment.large_arc ? "1 " : "0 ", segment.clockwise ? "1 " : "0 ",
                     svgNumber(segment.x), " ", svgNumber(segment.y)});
    } else {
      append(body_, {"L", svgNumber(segment.x), " ", svgNumber(segment.y)});
    }
  }
  append(body_, {"\" ", attributes, "/>\n"});
}

void SvgWriter::polygon(const std::vector<std::pair<double, double>>& vertices,
                        std::string_view attributes) {
  append(body_, {"<polygon points=\"", points(vertices), "\" ", attributes, "/>\n"});
}

void SvgWriter::text(double x, double y, std::string_view content, double font_size,
                     std::string_view anchor, std::string_view attributes) {
  append(body_, {"<text x=\"", svgNumber(x), "\" y=\"", svgNumber(y), "\" font-size=\"",
                 svgNumber(font_size), "\" text-anchor=\"", anchor, "\"",
                 attributes.empty() ? "" : " ", attributes, ">", escapeXml(content), "</text>\n"});
}

void SvgWriter::verticalText(double x, double y, std::string_view content, double font_size) {
  const std::string px = svgNumber(x), py = svgNumber(y);
  append(body_, {"<text x=\"", px, "\" y=\"", py, "\" font-size=\"", svgNumber(font_size),
                 "\" text-anchor=\"middle\" transform=\"rotate(-90 ", px, " ", py, ")\">",
                 escapeXml(content), "</text>\n"});
}

void SvgWriter::openGroup(std::string_view attributes) {
  append(body_, {"<g", attributes.empty() ? "" : " ", attributes, ">\n"});
  ++open_groups_;
}

void SvgWriter::closeGroup() {
  if (open_groups_ == 0) throw InvalidArgument("SvgWriter::closeGroup: no group is open");
  body_ += "</g>\n";
  --open_groups_;
}

void SvgWriter::openClippedGroup(double x, double y, double width, double height) {
  std::string id(kIdPlaceholder);
  append(id, {"clip", std::to_string(clip_count_++)});
  append(body_, {"<clipPath id=\"", id, "\">"});
  rect(x, y, width, height, "");
  body_ += "</clipPath>\n";
  std::string reference;
  append(reference, {"clip-path=\"url(#", id, ")\""});
  openGroup(reference);
}

void SvgWriter::raw(std::string_view markup) { body_ += markup; }

std::string SvgWriter::finish() {
  while (open_groups_ > 0) closeGroup();
  body_ += "</svg>\n";
  char prefix[32];
  std::snprintf(prefix, sizeof prefix, "igmpc-%016llx-",
                static_cast<unsigned long long>(fnv1a(body_)));
  std::string out;
  out.reserve(body_.size() + 64);
  std::size_t start = 0;
  for (std::size_t at = body_.find(kIdPlaceholder); at != std::string::npos;
       at = body_.find(kIdPlaceholder, start)) {
    out.append(body_, start, at - start);
    out += prefix;
    start = at + kIdPlaceholder.size();
  }
  out.append(body_, start, std::string::npos);
  body_.clear();
  return out;
}

void drawMarker(SvgWriter& svg, MarkerShape shape, double x, double y, double size,
                std::string_view colour, bool filled) {
  const std::string fill = filled ? std::string(colour) : std::string("#ffffff");
  const std::string style =
      "fill=\"" + fill + "\" stroke=\"" + std::string(colour) + "\" stroke-width=\"1.5\"";
  const double h = size / 2.0;
  switch (shape) {
    case MarkerShape::kCircle:
      svg.circle(x, y, h, style);
      break;
    case MarkerShape::kDot:
      svg.circle(x, y, h,
                 "fill=\"" + std::string(colour) +
                     "\" stroke=\"#ffffff\" "
                     "stroke-width=\"0.8\"");
      break;
    case MarkerShape::kSquare:
      svg.rect(x - 0.85 * h, y - 0.85 * h, 1.7 * h, 1.7 * h, style);
      break;
    case MarkerShape::kTriangle:
      svg.polygon({{x, y - 1.1 * h}, {x + h, y + 0.75 * h}, {x - h, y + 0.75 * h}}, style);
      break;
    case MarkerShape::kDiamond:
      svg.polygon({{x, y - 1.15 * h}, {x + h, y}, {x, y + 1.15 * h}, {x - h, y}}, style);
      break;
    case MarkerShape::kCross: {
      const std::string stroke =
          "stroke=\"" + std::string(colour) + "\" stroke-width=\"2\" stroke-linecap=\"round\"";
      svg.line(x - h, y - h, x + h, y + h, stroke);
      svg.line(x - h, y + h, x + h, y - h, stroke);
      break;
    }
  }
}

double legendHeight(const std::vector<LegendEntry>& entries) {
  return entries.empty() ? 0.0 : 2 * kLegendPadding + kLegendRow * entries.size() - 4.0;
}

double legendWidth(const std::vector<LegendEntry>& entries, int max_label_characters) {
  double widest = 0.0;
  for (const LegendEntry& entry : entries) {
    widest = std::max(widest, estimatedTextWidth(truncateText(entry.label, max_label_characters),
                                                 kLegendFontSize));
  }
  return entries.empty() ? 0.0 : 2 * kLegendPadding + kLegendSymbolWidth + 6.0 + widest;
}

void drawLegend(SvgWriter& svg, const std::vector<LegendEntry>& entries, double x, double y,
                int max_label_characters) {
  if (entries.empty()) return;
  svg.openGroup("class=\"legend\"");
  svg.rect(x, y, legendWidth(entries, max_label_characters), legendHeight(entries),
           "fill=\"#ffffff\" fill-opacity=\"0.9\" stroke=\"#999999\" stroke-width=\"0.8\" "
           "rx=\"3\"");
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& entry = entries[i];
    const double row_centre = y + kLegendPadding + kLegendRow * i + 7.0;
    const double symbol_left = x + kLegendPadding;
    const double symbol_centre = symbol_left + kLegendSymbolWidth / 2.0;
    const std::string dash =
        entry.dash.empty() ? std::string() : " stroke-dasharray=\"" + entry.dash + "\"";
    if (entry.line) {
      svg.line(symbol_left, row_centre, symbol_left + kLegendSymbolWidth, row_centre,
               "stroke=\"" + entry.colour + "\" stroke-width=\"2\"" + dash);
    }
    if (entry.ellipse) {
      svg.ellipse(symbol_centre, row_centre, 11.0, 5.0, -25.0,
                  "fill=\"" + entry.colour + "\" fill-opacity=\"0.12\" stroke=\"" + entry.colour +
                      "\" stroke-width=\"1.3\"");
    }
    if (entry.circle) {
      svg.circle(symbol_centre, row_centre, 6.5,
                 "fill=\"none\" stroke=\"" + entry.colour + "\" stroke-width=\"1.5\"" + dash);
    }
    if (entry.box) {
      svg.rect(symbol_centre - 6.5, row_centre - 6.5, 13.0, 13.0,
               "fill=\"none\" stroke=\"" + entry.colour + "\" stroke-width=\"2\"" + dash);
    }
    if (entry.tick) {
      svg.line(symbol_centre, row_centre - 5.0, symbol_centre, row_centre + 5.0,
               "stroke=\"" + entry.colour + "\" stroke-width=\"1.5\"");
    }
    if (entry.marker)
      drawMarker(svg, entry.shape, symbol_centre, row_centre, 8.0, entry.colour, entry.filled);
    svg.text(symbol_left + kLegendSymbolWidth + 6.0, row_centre + 4.2,
             truncateText(entry.label, max_label_characters), kLegendFontSize, "start");
  }
  svg.closeGroup();
}

const std::vector<std::string>& seriesPalette() {
  static const std::vector<std::string> palette = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                   "#E69F00", "#56B4E9", "#000000", "#8C564B"};
  return palette;
}

}  // namespace igmpc::report
