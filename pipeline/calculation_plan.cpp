#include "pipeline/calculation_plan.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "core/polygon.h"
#include "io/colour_map.h"
#include "io/field_vtk.h"
#include "io/html_report.h"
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

namespace {

// A plan laid out once, in the PNG's pixel coordinates, for both renderers:
// what goes where and in which colour.
struct Mark {
  int x = 0, y = 0;
  Rgb8 ink{};
  std::string text;  // empty: the cell has no room for the value
};
struct Label {
  int x = 0, y = 0, w = 0, h = 0;  // the white box
  std::string text;
};
struct PlanLayout {
  int width = 0, height = 0;
  int mapX = kMargin, mapY = kTitle;
  PlanSize map;
  double top = 1;               // the colour scale's top value
  std::vector<Rgb8> mapPixels;  // map.width x map.height
  std::vector<Vec2d> outline;
  std::vector<std::vector<Vec2d>> runs;  // isolux lines, inside the polygon
  std::vector<Mark> marks;               // grid points
  std::vector<Label> labels;             // isolux labels
  std::string name, unitLabel, lowerLeft, upperRight;
  int barX = 0, barWidth = 22, barHeight = 0;
  std::array<std::string, 3> stats;
  int boxY = 0;
};

PlanLayout layOut(const CalculationResult& result, std::span<const Vec3d> polygon,
                  std::span<const double> raster, std::string_view unit,
                  std::span<const Isoline> isolines) {
  PlanLayout l;
  l.map = planSize(result.grid);
  const PlanSize& map = l.map;
  ISOLUX_CHECK_EQ(raster.size(), static_cast<std::size_t>(map.width) * map.height);
  l.unitLabel = unit == "W/m^2" ? "W/M^2" : std::string(unit);
  l.width = std::max(kMargin + map.width + kLegend, 2 * kMargin + 6 * 12 * 6);
  l.height = kTitle + map.height + kStats + kMargin;
  l.top = roundUp(result.maximum);
  l.name = result.name;

  // The map: false colour inside the polygon.
  l.mapPixels.resize(raster.size());
  for (std::size_t k = 0; k < raster.size(); ++k)
    l.mapPixels[k] = std::isnan(raster[k]) ? kOutside : falseColour(raster[k] / l.top);
  // Where a point of the surface lands on the map (u across, v up).
  const FaceFrame& frame = result.grid.frame;
  const auto toMap = [&](const Vec3d& p) {
    double s, t;
    frame.local(p, s, t);
    return Vec2d{l.mapX + s * map.width, l.mapY + (1 - t) * map.height};
  };
  for (const Vec3d& p : polygon)
    l.outline.push_back(toMap(p));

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
  l.lowerLeft = corner(frame.point(0, 0));
  l.upperRight = corner(frame.point(1, 1));

  // The grid points, and their values where a cell has room for them
  // (their places kept: no isolux label covers one).
  std::vector<std::array<int, 4>> values;  // x0, y0, x1, y1
  const double cellPixels = std::min(result.grid.cellU / frame.width * map.width,
                                     result.grid.cellV / frame.height * map.height);
  for (std::size_t i = 0; i < result.grid.points.size(); ++i) {
    const Vec2d at = toMap(result.grid.points[i]);
    Mark m;
    m.x = static_cast<int>(std::lround(at.x));
    m.y = static_cast<int>(std::lround(at.y));
    m.ink = inkOn(falseColour(result.values[i] / l.top));
    const std::string text = label(result.values[i]);
    if (cellPixels >= textWidth(text) + 6 && cellPixels >= 2 * kGlyphHeight + 8) {
      m.text = text;
      values.push_back(
          {m.x - textWidth(text) / 2, m.y - 2, m.x + textWidth(text) / 2, m.y + 4 + kGlyphHeight});
    }
    l.marks.push_back(std::move(m));
  }

  // The isolux lines, inside the polygon (a cell the polygon cuts carries
  // its line past the outline), each labelled where it runs long enough on
  // the map to carry the label: at its middle, else a place nearer its
  // ends, where the label covers no other label nor a grid value. The same
  // level's labels stay a third of the map apart: a level that the regions
  // of a face cut into pieces needs no label on each.
  const int sameLevelGap = std::max(map.width, map.height) / 3;
  std::vector<double> labelLevels;
  for (const Isoline& line : isolines) {
    std::vector<Vec2d> points;
    for (const Vec3d& p : line.points)
      points.push_back(toMap(p));
    double length = 0;
    std::vector<Vec2d> run;
    for (std::size_t k = 1; k < points.size(); ++k) {
      const Vec2d& a = points[k - 1];
      const Vec2d& b = points[k];
      if (!insideCrossing(l.outline, a) || !insideCrossing(l.outline, b)) {
        if (run.size() > 1) l.runs.push_back(std::move(run));
        run.clear();
        continue;
      }
      if (run.empty()) run.push_back(a);
      run.push_back(b);
      length += std::hypot(b.x - a.x, b.y - a.y);
    }
    if (run.size() > 1) l.runs.push_back(std::move(run));
    const std::string text = label(line.level);
    const int w = textWidth(text) + 4, h = kGlyphHeight + 4;
    if (length < 3 * w) continue;
    for (const double f : {0.5, 0.35, 0.65, 0.2, 0.8}) {
      const Vec2d& at =
          points[static_cast<std::size_t>(f * static_cast<double>(points.size() - 1))];
      if (!insideCrossing(l.outline, at)) continue;
      const int x = static_cast<int>(std::lround(at.x)) - w / 2;
      const int y = static_cast<int>(std::lround(at.y)) - h / 2;
      const auto apart = [&](int x0, int y0, int x1, int y1, int gap) {
        return x0 > x + w + gap || x > x1 + gap || y0 > y + h + gap || y > y1 + gap;
      };
      bool free = std::all_of(values.begin(), values.end(),
                              [&](const auto& r) { return apart(r[0], r[1], r[2], r[3], 1); });
      for (std::size_t k = 0; k < l.labels.size() && free; ++k) {
        const Label& o = l.labels[k];
        free = apart(o.x, o.y, o.x + o.w, o.y + o.h,
                     labelLevels[k] == line.level ? sameLevelGap : 2 * w);
      }
      if (!free) continue;
      l.labels.push_back({x, y, w, h, text});
      labelLevels.push_back(line.level);
      break;
    }
  }

  // The legend beside the map, the statistics in a box below.
  l.barX = l.mapX + map.width + 24;
  l.barHeight = std::max(map.height, 120);
  l.boxY = l.mapY + std::max(map.height, l.barHeight) + 14;
  l.stats = {"E AVG " + label(result.average) + " " + l.unitLabel + "   E MIN " +
                 label(result.minimum) + "   E MAX " + label(result.maximum) + "   U0 " +
                 fixed(result.uniformity(), 2) + "   EMIN/EMAX " + fixed(result.minOverMax(), 2),
             result.certified
                 ? "EMIN OVER THE WHOLE SURFACE IN [" + label(result.certified->lower) + ", " +
                       label(result.certified->upper) + "] " + l.unitLabel
                 : "EMIN OVER THE WHOLE SURFACE: NOT CERTIFIED (NO CELL BOUNDS)",
             "GRID " + std::to_string(result.grid.points.size()) + " POINTS, CELLS " +
                 fixed(result.grid.cellU, 2) + " X " + fixed(result.grid.cellV, 2) + " M   AREA " +
                 fixed(result.area, 2) + " M^2"};
  return l;
}

std::string colour(const Rgb8& c) {
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", c[0], c[1], c[2]);
  return text;
}

std::string coordinate(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", v);
  return text;
}

std::string pointList(std::span<const Vec2d> points) {
  std::string out;
  for (const Vec2d& p : points) {
    if (!out.empty()) out += ' ';
    out += coordinate(p.x) + "," + coordinate(p.y);
  }
  return out;
}

}  // namespace

void writeCalculationPlan(const std::string& path, const CalculationResult& result,
                          std::span<const Vec3d> polygon, std::span<const double> raster,
                          std::string_view unit, std::span<const Isoline> isolines) {
  const PlanLayout l = layOut(result, polygon, raster, unit, isolines);
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(l.width) * l.height * 3, 255);
  RgbCanvas canvas{l.width, l.height, pixels};
  drawText(canvas, kMargin, 12, l.name, kInk, 2);
  for (int y = 0; y < l.map.height; ++y)
    for (int x = 0; x < l.map.width; ++x)
      canvas.set(l.mapX + x, l.mapY + y,
                 l.mapPixels[static_cast<std::size_t>(y) * l.map.width + x]);
  for (std::size_t k = 0; k < l.outline.size(); ++k) {
    const Vec2d& a = l.outline[k];
    const Vec2d& b = l.outline[(k + 1) % l.outline.size()];
    drawLine(canvas, a.x - 1, a.y - 1, b.x - 1, b.y - 1, kBlack);
  }
  drawText(canvas, l.mapX, l.mapY + l.map.height + 4, l.lowerLeft, kInk);
  drawText(canvas, l.mapX + l.map.width - textWidth(l.upperRight), l.mapY - 10, l.upperRight, kInk);
  for (const Mark& m : l.marks) {
    canvas.fill(m.x - 1, m.y - 1, m.x + 2, m.y + 2, m.ink);
    if (!m.text.empty()) drawText(canvas, m.x - textWidth(m.text) / 2, m.y + 4, m.text, m.ink);
  }
  for (const std::vector<Vec2d>& run : l.runs)
    for (std::size_t k = 1; k < run.size(); ++k)
      drawThinLine(canvas, run[k - 1].x, run[k - 1].y, run[k].x, run[k].y, kInk);
  for (const Label& label : l.labels) {
    canvas.fill(label.x, label.y, label.x + label.w, label.y + label.h, kWhite);
    drawText(canvas, label.x + 2, label.y + 2, label.text, kInk);
  }
  for (int y = 0; y < l.barHeight; ++y) {
    const Rgb8 c = falseColour(1 - static_cast<double>(y) / (l.barHeight - 1));
    canvas.fill(l.barX, l.mapY + y, l.barX + l.barWidth, l.mapY + y + 1, c);
  }
  for (int k = 0; k <= 4; ++k) {
    const int y = l.mapY + static_cast<int>(std::lround((l.barHeight - 1) * (1 - k / 4.0)));
    canvas.fill(l.barX + l.barWidth, y, l.barX + l.barWidth + 5, y + 1, kInk);
    drawText(canvas, l.barX + l.barWidth + 8, y - kGlyphHeight / 2 - 1, label(l.top * k / 4), kInk);
  }
  drawText(canvas, l.barX, l.mapY - 16, l.unitLabel, kInk);
  const int boxRight = l.width - kMargin;
  canvas.fill(kMargin, l.boxY, boxRight, l.boxY + 1, kInk);
  canvas.fill(kMargin, l.boxY + kStats - 14, boxRight, l.boxY + kStats - 13, kInk);
  canvas.fill(kMargin, l.boxY, kMargin + 1, l.boxY + kStats - 13, kInk);
  canvas.fill(boxRight - 1, l.boxY, boxRight, l.boxY + kStats - 13, kInk);
  for (int k = 0; k < 3; ++k)
    drawText(canvas, kMargin + 10, l.boxY + 10 + 20 * k, l.stats[static_cast<std::size_t>(k)], kInk,
             1);
  writePng(path, l.width, l.height, pixels);
}

std::string calculationPlanSvg(const CalculationResult& result, std::span<const Vec3d> polygon,
                               std::span<const double> raster, std::string_view unit,
                               std::span<const Isoline> isolines) {
  const PlanLayout l = layOut(result, polygon, raster, unit, isolines);
  std::vector<std::uint8_t> map;
  map.reserve(l.mapPixels.size() * 3);
  for (const Rgb8& c : l.mapPixels)
    map.insert(map.end(), c.begin(), c.end());
  const std::string w = std::to_string(l.width), h = std::to_string(l.height);
  std::string svg =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
      w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h +
      "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n<title>" +
      htmlEscape(l.name) + "</title>\n<rect width=\"" + w + "\" height=\"" + h +
      "\" fill=\"#ffffff\"/>\n";
  svg += "<text x=\"" + std::to_string(kMargin) + "\" y=\"28\" font-size=\"18\" fill=\"" +
         colour(kInk) + "\">" + htmlEscape(l.name) + "</text>\n";
  // The false colour as the PNG's pixels (the values between the vector
  // marks are the raster's, not vector shapes).
  svg += "<image x=\"" + std::to_string(l.mapX) + "\" y=\"" + std::to_string(l.mapY) +
         "\" width=\"" + std::to_string(l.map.width) + "\" height=\"" +
         std::to_string(l.map.height) +
         "\" preserveAspectRatio=\"none\" image-rendering=\"pixelated\" "
         "href=\"data:image/png;base64," +
         base64(pngBytes(l.map.width, l.map.height, map)) + "\"/>\n";
  svg += "<polygon points=\"" + pointList(l.outline) +
         "\" fill=\"none\" stroke=\"#000000\" stroke-width=\"1.5\"/>\n";
  svg +=
      "<g class=\"isolux\" fill=\"none\" stroke=\"" + colour(kInk) + "\" stroke-width=\"0.9\">\n";
  for (const std::vector<Vec2d>& run : l.runs)
    svg += "<polyline points=\"" + pointList(run) + "\"/>\n";
  svg += "</g>\n<g class=\"grid\" font-size=\"9\" text-anchor=\"middle\">\n";
  for (const Mark& m : l.marks) {
    svg += "<circle cx=\"" + std::to_string(m.x) + "\" cy=\"" + std::to_string(m.y) +
           "\" r=\"1.3\" fill=\"" + colour(m.ink) + "\"/>\n";
    if (!m.text.empty())
      svg += "<text x=\"" + std::to_string(m.x) + "\" y=\"" + std::to_string(m.y + 11) +
             "\" fill=\"" + colour(m.ink) + "\">" + m.text + "</text>\n";
  }
  svg += "</g>\n<g class=\"labels\" font-size=\"9\" text-anchor=\"middle\">\n";
  for (const Label& label : l.labels)
    svg += "<rect x=\"" + std::to_string(label.x) + "\" y=\"" + std::to_string(label.y) +
           "\" width=\"" + std::to_string(label.w) + "\" height=\"" + std::to_string(label.h) +
           "\" fill=\"#ffffff\"/><text x=\"" + std::to_string(label.x + label.w / 2) + "\" y=\"" +
           std::to_string(label.y + label.h - 2) + "\" fill=\"" + colour(kInk) + "\">" +
           label.text + "</text>\n";
  svg += "</g>\n<g font-size=\"9\" fill=\"" + colour(kInk) + "\">\n";
  svg += "<text x=\"" + std::to_string(l.mapX) + "\" y=\"" +
         std::to_string(l.mapY + l.map.height + 12) + "\">" + l.lowerLeft + "</text>\n";
  svg += "<text x=\"" + std::to_string(l.mapX + l.map.width) + "\" y=\"" +
         std::to_string(l.mapY - 4) + "\" text-anchor=\"end\">" + l.upperRight + "</text>\n";
  // The colour scale: the false colour's stops, 0 at the bottom.
  svg += "<defs><linearGradient id=\"scale\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">";
  for (int k = 0; k <= 10; ++k)
    svg += "<stop offset=\"" + coordinate(k / 10.0) + "\" stop-color=\"" +
           colour(falseColour(k / 10.0)) + "\"/>";
  svg += "</linearGradient></defs>\n<rect x=\"" + std::to_string(l.barX) + "\" y=\"" +
         std::to_string(l.mapY) + "\" width=\"" + std::to_string(l.barWidth) + "\" height=\"" +
         std::to_string(l.barHeight) + "\" fill=\"url(#scale)\"/>\n";
  for (int k = 0; k <= 4; ++k) {
    const double y = l.mapY + (l.barHeight - 1) * (1 - k / 4.0);
    svg += "<line x1=\"" + std::to_string(l.barX + l.barWidth) + "\" x2=\"" +
           std::to_string(l.barX + l.barWidth + 5) + "\" y1=\"" + coordinate(y) + "\" y2=\"" +
           coordinate(y) + "\" stroke=\"" + colour(kInk) + "\"/><text x=\"" +
           std::to_string(l.barX + l.barWidth + 8) + "\" y=\"" + coordinate(y + 3) + "\">" +
           label(l.top * k / 4) + "</text>\n";
  }
  svg += "<text x=\"" + std::to_string(l.barX) + "\" y=\"" + std::to_string(l.mapY - 8) + "\">" +
         htmlEscape(std::string(unit)) + "</text>\n";
  svg += "<rect x=\"" + std::to_string(kMargin) + "\" y=\"" + std::to_string(l.boxY) +
         "\" width=\"" + std::to_string(l.width - 2 * kMargin) + "\" height=\"" +
         std::to_string(kStats - 13) + "\" fill=\"none\" stroke=\"" + colour(kInk) + "\"/>\n";
  for (int k = 0; k < 3; ++k)
    svg += "<text x=\"" + std::to_string(kMargin + 10) + "\" y=\"" +
           std::to_string(l.boxY + 18 + 20 * k) +
           "\" font-size=\"11\" xml:space=\"preserve\" style=\"white-space: pre\">" +
           htmlEscape(l.stats[static_cast<std::size_t>(k)]) + "</text>\n";
  return svg + "</g>\n</svg>\n";
}

}  // namespace isolux
