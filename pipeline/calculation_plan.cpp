#include "pipeline/calculation_plan.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "core/polygon.h"
#include "io/colour_map.h"
#include "io/field_vtk.h"
#include "io/image.h"
#include "io/isolux_vtp.h"
#include "io/raster_text.h"
#include "pipeline/solve_files.h"

namespace isolux {

namespace {

constexpr int kMapWidth = 640, kMapHeight = 480;  // the map's largest size, px
constexpr int kMargin = 24, kTitle = 40, kLegend = 150, kStats = 86;
constexpr Rgb8 kWhite = {255, 255, 255}, kBlack = {0, 0, 0}, kInk = {40, 40, 40};
constexpr Rgb8 kOutside = {235, 235, 235};

// The legend's top: the least of 1, 2, 2.5, 5 x 10^k at or above `v`.
double roundUp(double v) {
  if (!(v > 0)) return 1;
  const double decade = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * decade >= v * (1 - 1e-12)) return m * decade;
  return 10 * decade;
}

// A value as a label: whole numbers from 10 on, else two significant digits.
std::string label(double v) {
  char buffer[32];
  if (!std::isfinite(v)) return "-";
  if (std::abs(v) >= 10)
    std::snprintf(buffer, sizeof buffer, "%.0f", v);
  else
    std::snprintf(buffer, sizeof buffer, "%.2g", v);
  return buffer;
}

std::string fixed(double v, int digits) {
  char buffer[32];
  if (!std::isfinite(v)) return "-";
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

// Black or white, whichever reads on `background`.
Rgb8 inkOn(const Rgb8& background) {
  const double y = 0.2126 * background[0] + 0.7152 * background[1] + 0.0722 * background[2];
  return y > 140 ? kBlack : kWhite;
}

void drawLine(RgbCanvas& canvas, double x0, double y0, double x1, double y1, const Rgb8& c) {
  const int steps = static_cast<int>(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0)))) + 1;
  for (int i = 0; i <= steps; ++i) {
    const double f = static_cast<double>(i) / steps;
    const int x = static_cast<int>(std::lround(x0 + f * (x1 - x0)));
    const int y = static_cast<int>(std::lround(y0 + f * (y1 - y0)));
    canvas.fill(x, y, x + 2, y + 2, c);
  }
}

// One pixel wide, for the isolux lines.
void drawThinLine(RgbCanvas& canvas, double x0, double y0, double x1, double y1, const Rgb8& c) {
  const int steps = static_cast<int>(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0)))) + 1;
  for (int i = 0; i <= steps; ++i) {
    const double f = static_cast<double>(i) / steps;
    canvas.set(static_cast<int>(std::lround(x0 + f * (x1 - x0))),
               static_cast<int>(std::lround(y0 + f * (y1 - y0))), c);
  }
}

}  // namespace

PlanSize planSize(const CalculationGrid& grid) {
  const double w = grid.frame.width, h = grid.frame.height;
  const double scale = std::min(kMapWidth / w, kMapHeight / h);  // px per m
  return {std::max(1, static_cast<int>(std::lround(w * scale))),
          std::max(1, static_cast<int>(std::lround(h * scale)))};
}

std::vector<Isoline> planIsolines(const SceneSolution& solution, std::size_t k,
                                  const CalculationResult& result, std::string_view unit) {
  if (!(result.maximum > result.minimum)) return {};
  const std::vector<FieldSurface> surfaces = fieldSurfaces(solution, k, k + 1);
  const FieldGrid grid(surfaces, unit);
  // Fewer lines than isolux.vtp draws, so that a plan stays readable:
  // every other level until at most 8 are left (each then a multiple of
  // twice the step, still round).
  std::vector<double> levels = roundLevels(result.minimum, result.maximum);
  while (levels.size() > 8) {
    const double step = 2 * (levels[1] - levels[0]);
    std::vector<double> kept;
    for (double v : levels)
      if (std::abs(v / step - std::round(v / step)) < 1e-6) kept.push_back(v);
    if (kept.size() == levels.size() || kept.empty()) break;
    levels = std::move(kept);
  }
  return fieldIsolines(grid.contents(), levels);
}

void writeCalculationPlan(const std::string& path, const CalculationResult& result,
                          std::span<const Vec3d> polygon, std::span<const double> raster,
                          std::string_view unit, std::span<const Isoline> isolines) {
  const PlanSize map = planSize(result.grid);
  ISOLUX_CHECK_EQ(raster.size(), static_cast<std::size_t>(map.width) * map.height);
  const std::string unitLabel = unit == "W/m^2" ? "W/M^2" : std::string(unit);
  const int width = std::max(kMargin + map.width + kLegend, 2 * kMargin + 6 * 12 * 6);
  const int height = kTitle + map.height + kStats + kMargin;
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(width) * height * 3, 255);
  RgbCanvas canvas{width, height, pixels};
  const int mapX = kMargin, mapY = kTitle;
  const double top = roundUp(result.maximum);

  // Title: the surface's name.
  drawText(canvas, kMargin, 12, result.name, kInk, 2);

  // The map: false colour inside the polygon.
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) {
      const double e = raster[static_cast<std::size_t>(y) * map.width + x];
      canvas.set(mapX + x, mapY + y, std::isnan(e) ? kOutside : falseColour(e / top));
    }
  // Where a point of the surface lands on the map (u across, v up).
  const FaceFrame& frame = result.grid.frame;
  const auto toMap = [&](const Vec3d& p, double& x, double& y) {
    double s, t;
    frame.local(p, s, t);
    x = mapX + s * map.width;
    y = mapY + (1 - t) * map.height;
  };
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    double x0, y0, x1, y1;
    toMap(polygon[k], x0, y0);
    toMap(polygon[(k + 1) % polygon.size()], x1, y1);
    drawLine(canvas, x0 - 1, y0 - 1, x1 - 1, y1 - 1, kBlack);
  }

  // Two corners' coordinates, so that the plan can be placed in the room.
  // (Appended piece by piece: g++ 12 warns, wrongly, of an overlapping
  // copy in the chained operator+.)
  const auto corner = [](const Vec3d& p) {
    std::string text = "(";
    text += fixed(p.x, 2);
    text += ", ";
    text += fixed(p.y, 2);
    text += ", ";
    text += fixed(p.z, 2);
    text += ")";
    return text;
  };
  drawText(canvas, mapX, mapY + map.height + 4, corner(frame.point(0, 0)), kInk);
  const std::string far = corner(frame.point(1, 1));
  drawText(canvas, mapX + map.width - textWidth(far), mapY - 10, far, kInk);

  // The grid points, and their values where a cell has room for them
  // (their places kept: no isolux label covers one).
  std::vector<std::array<int, 4>> values;  // x0, y0, x1, y1
  const double cellPixels = std::min(result.grid.cellU / frame.width * map.width,
                                     result.grid.cellV / frame.height * map.height);
  for (std::size_t i = 0; i < result.grid.points.size(); ++i) {
    double x, y;
    toMap(result.grid.points[i], x, y);
    const int px = static_cast<int>(std::lround(x)), py = static_cast<int>(std::lround(y));
    const Rgb8 under = falseColour(result.values[i] / top);
    const Rgb8 ink = inkOn(under);
    canvas.fill(px - 1, py - 1, px + 2, py + 2, ink);
    const std::string text = label(result.values[i]);
    if (cellPixels >= textWidth(text) + 6 && cellPixels >= 2 * kGlyphHeight + 8) {
      drawText(canvas, px - textWidth(text) / 2, py + 4, text, ink);
      values.push_back(
          {px - textWidth(text) / 2, py - 2, px + textWidth(text) / 2, py + 4 + kGlyphHeight});
    }
  }

  // The isolux lines, inside the polygon (a cell the polygon cuts carries
  // its line past the outline), each labelled at its middle where it runs
  // long enough on the map to carry the label.
  std::vector<Vec2d> outline;
  for (const Vec3d& p : polygon) {
    double x, y;
    toMap(p, x, y);
    outline.push_back({x, y});
  }
  struct Placed {
    int x0, y0, x1, y1;
    double level;
  };
  std::vector<Placed> labels;
  // The same level's labels a third of the map apart at least: a level
  // the regions of a face cut into pieces needs no label on each.
  const int sameLevelGap = std::max(map.width, map.height) / 3;
  for (const Isoline& line : isolines) {
    std::vector<Vec2d> points;
    for (const Vec3d& p : line.points) {
      double x, y;
      toMap(p, x, y);
      points.push_back({x, y});
    }
    double length = 0;
    for (std::size_t k = 1; k < points.size(); ++k) {
      const Vec2d& a = points[k - 1];
      const Vec2d& b = points[k];
      if (!insideCrossing(outline, a) || !insideCrossing(outline, b)) continue;
      drawThinLine(canvas, a.x, a.y, b.x, b.y, kInk);
      length += std::hypot(b.x - a.x, b.y - a.y);
    }
    const std::string text = label(line.level);
    const int w = textWidth(text) + 4, h = kGlyphHeight + 4;
    if (length < 3 * w) continue;
    // The middle of the line, else a place nearer its ends, where the
    // label covers no other label (a line cut into pieces by the cells'
    // regions would otherwise print its level at every piece) nor a
    // grid value.
    for (const double f : {0.5, 0.35, 0.65, 0.2, 0.8}) {
      const Vec2d& at =
          points[static_cast<std::size_t>(f * static_cast<double>(points.size() - 1))];
      if (!insideCrossing(outline, at)) continue;
      const int x = static_cast<int>(std::lround(at.x)) - w / 2;
      const int y = static_cast<int>(std::lround(at.y)) - h / 2;
      const auto apart = [&](int x0, int y0, int x1, int y1, int gap) {
        return x0 > x + w + gap || x > x1 + gap || y0 > y + h + gap || y > y1 + gap;
      };
      const bool free = std::all_of(labels.begin(), labels.end(),
                                    [&](const Placed& p) {
                                      return apart(p.x0, p.y0, p.x1, p.y1,
                                                   p.level == line.level ? sameLevelGap : 2 * w);
                                    }) &&
                        std::all_of(values.begin(), values.end(), [&](const auto& r) {
                          return apart(r[0], r[1], r[2], r[3], 1);
                        });
      if (!free) continue;
      labels.push_back({x, y, x + w, y + h, line.level});
      canvas.fill(x, y, x + w, y + h, kWhite);
      drawText(canvas, x + 2, y + 2, text, kInk);
      break;
    }
  }

  // The legend: the colour bar from 0 to its top, five labels, the unit.
  const int barX = mapX + map.width + 24, barWidth = 22, barHeight = std::max(map.height, 120);
  for (int y = 0; y < barHeight; ++y) {
    const Rgb8 c = falseColour(1 - static_cast<double>(y) / (barHeight - 1));
    canvas.fill(barX, mapY + y, barX + barWidth, mapY + y + 1, c);
  }
  for (int k = 0; k <= 4; ++k) {
    const int y = mapY + static_cast<int>(std::lround((barHeight - 1) * (1 - k / 4.0)));
    canvas.fill(barX + barWidth, y, barX + barWidth + 5, y + 1, kInk);
    drawText(canvas, barX + barWidth + 8, y - kGlyphHeight / 2 - 1, label(top * k / 4), kInk);
  }
  drawText(canvas, barX, mapY - 16, unitLabel, kInk);

  // The statistics in a box.
  const int boxY = mapY + std::max(map.height, barHeight) + 14;
  const int boxRight = width - kMargin;
  canvas.fill(kMargin, boxY, boxRight, boxY + 1, kInk);
  canvas.fill(kMargin, boxY + kStats - 14, boxRight, boxY + kStats - 13, kInk);
  canvas.fill(kMargin, boxY, kMargin + 1, boxY + kStats - 13, kInk);
  canvas.fill(boxRight - 1, boxY, boxRight, boxY + kStats - 13, kInk);
  const std::string lines[] = {
      "E AVG " + label(result.average) + " " + unitLabel + "   E MIN " + label(result.minimum) +
          "   E MAX " + label(result.maximum) + "   U0 " + fixed(result.uniformity(), 2) +
          "   EMIN/EMAX " + fixed(result.minOverMax(), 2),
      result.certified ? "EMIN OVER THE WHOLE SURFACE IN [" + label(result.certified->lower) +
                             ", " + label(result.certified->upper) + "] " + unitLabel
                       : "EMIN OVER THE WHOLE SURFACE: NOT CERTIFIED (NO CELL BOUNDS)",
      "GRID " + std::to_string(result.grid.points.size()) + " POINTS, CELLS " +
          fixed(result.grid.cellU, 2) + " X " + fixed(result.grid.cellV, 2) + " M   AREA " +
          fixed(result.area, 2) + " M^2"};
  for (int k = 0; k < 3; ++k)
    drawText(canvas, kMargin + 10, boxY + 10 + 20 * k, lines[k], kInk, 1);
  writePng(path, width, height, pixels);
}

}  // namespace isolux
