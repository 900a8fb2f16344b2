// Adaptive, bounded cubature of a luminaire's opening (sampling/luminaire.h).
#include "sampling/luminaire.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "core/clip.h"
#include "core/error.h"
#include "core/parallel.h"
#include "sampling/inverse_square_factor.h"
#include "sampling/irradiance.h"
#include "sampling/luminaire_ranges.h"

namespace isolux {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegree = kPi / 180;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kAnglePad = kLuminaireAnglePad;

// A cell of the opening: [a0, a1] x [b0, b1] in (u, v) for a rectangle, in
// (rho, phi) for a disc; its bounds and estimate in cd (times 1/A later).
struct Cell {
  double a0 = 0, a1 = 0, b0 = 0, b1 = 0;
  double lower = 0, upper = 0, estimate = 0;
  bool gapDominates = false;  // polar cells: the polygons' gap, not the directions, sets the width
  double width() const { return upper - lower; }
};

Vec3d planePoint(double u, double v) {
  return {u, v, 0};
}

double polygonArea(const std::vector<Vec3d>& p) {
  double sum = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3d& a = p[i];
    const Vec3d& b = p[i + 1 == p.size() ? 0 : i + 1];
    sum += a.x * b.y - a.y * b.x;
  }
  return 0.5 * sum;
}

// A convex piece of the visible region, counter-clockwise about +z, with
// the half-planes of its edges (inward normals) and its box.
struct VisiblePiece {
  std::vector<Vec3d> vertices;
  std::vector<Plane> edges;
  double x0 = kInfinity, x1 = -kInfinity, y0 = kInfinity, y1 = -kInfinity;
};

std::vector<VisiblePiece> visiblePieces(std::span<const std::vector<Vec3d>> polygons) {
  std::vector<VisiblePiece> out;
  for (const std::vector<Vec3d>& polygon : polygons) {
    if (polygon.size() < 3) continue;
    VisiblePiece piece;
    for (const Vec3d& v : polygon)
      piece.vertices.push_back({v.x, v.y, 0});
    const double area = polygonArea(piece.vertices);
    if (!(area != 0)) continue;
    if (area < 0) std::reverse(piece.vertices.begin(), piece.vertices.end());
    for (std::size_t i = 0; i < piece.vertices.size(); ++i) {
      const Vec3d& a = piece.vertices[i];
      const Vec3d& b = piece.vertices[i + 1 == piece.vertices.size() ? 0 : i + 1];
      const Vec3d inward{a.y - b.y, b.x - a.x, 0};
      piece.edges.push_back({inward, dot(inward, a)});
      piece.x0 = std::min(piece.x0, a.x);
      piece.x1 = std::max(piece.x1, a.x);
      piece.y0 = std::min(piece.y0, a.y);
      piece.y1 = std::max(piece.y1, a.y);
    }
    out.push_back(std::move(piece));
  }
  return out;
}

// The parts of a convex polygon (z = 0) inside each piece (empty ones left
// out): the pieces are disjoint, so the parts tile its visible part.
std::vector<std::vector<Vec3d>> clippedParts(const std::vector<Vec3d>& polygon,
                                             std::span<const VisiblePiece> pieces) {
  double x0 = kInfinity, x1 = -kInfinity, y0 = kInfinity, y1 = -kInfinity;
  for (const Vec3d& v : polygon) {
    x0 = std::min(x0, v.x);
    x1 = std::max(x1, v.x);
    y0 = std::min(y0, v.y);
    y1 = std::max(y1, v.y);
  }
  std::vector<std::vector<Vec3d>> out;
  for (const VisiblePiece& piece : pieces) {
    if (piece.x0 >= x1 || piece.x1 <= x0 || piece.y0 >= y1 || piece.y1 <= y0) continue;
    std::vector<Vec3d> part = polygon;
    for (const Plane& edge : piece.edges) {
      part = clipConvexPolygon(part, edge);
      if (part.size() < 3) break;
    }
    if (part.size() >= 3 && polygonArea(part) > 0) out.push_back(std::move(part));
  }
  return out;
}

// The opening's cells and their bounds for one receiver point, all in the
// luminaire's frame (the opening in the plane z = 0). With `visible`, only
// the part of the opening inside those pieces emits: each cell's factors
// are those of its polygons' parts inside them (the integrands are >= 0, so
// the inner polygon's visible part still bounds from below and the outer's
// from above), and its cone of directions is still the whole cell's.
class OpeningCubature {
 public:
  OpeningCubature(const LuminaireEmitter& luminaire, const Vec3d& x, const Vec3d& n,
                  const std::vector<VisiblePiece>* visible = nullptr)
      : distribution_(*luminaire.distribution),
        opening_(luminaire.opening),
        x_(x),
        n_(n),
        visible_(visible) {
    // The face x sees: the front (normal -z) from below, the back from above.
    faceNormal_ = {0, 0, x.z < 0 ? -1.0 : 1.0};
  }

  std::vector<Cell> initialCells() const {
    if (opening_.shape == LuminousOpening::Shape::kRectangle) {
      const double l = 0.5 * opening_.length, w = 0.5 * opening_.width;
      return {Cell{-l, l, -w, w}};
    }
    // A disc: one cell, the whole of it.
    return {Cell{0, 0.5 * opening_.length, 0, 2 * kPi}};
  }

  std::array<Cell, 2> split(const Cell& c) const {
    Cell first = c, second = c;
    // A polar cell whose interval is mostly its polygons' gap (which only
    // a narrower angle closes) is halved in angle; others along their
    // longer extent.
    const bool polar = opening_.shape == LuminousOpening::Shape::kDisc;
    const bool alongA =
        polar ? !c.gapDominates && c.b1 - c.b0 <= kPi / 2 && (c.a1 - c.a0) >= c.a1 * (c.b1 - c.b0)
              : (c.a1 - c.a0) >= (c.b1 - c.b0);
    if (alongA) {
      first.a1 = second.a0 = 0.5 * (c.a0 + c.a1);
    } else {
      first.b1 = second.b0 = 0.5 * (c.b0 + c.b1);
    }
    return {first, second};
  }

  void evaluate(Cell& c) const {
    // The cell between an inner and an outer convex polygon (the same for
    // rectangles), counter-clockwise about +z; its exact area; a point in it.
    std::vector<Vec3d> inner, outer;
    double area = 0;
    Vec3d centre;
    if (opening_.shape == LuminousOpening::Shape::kRectangle) {
      inner = {planePoint(c.a0, c.b0), planePoint(c.a1, c.b0), planePoint(c.a1, c.b1),
               planePoint(c.a0, c.b1)};
      outer = inner;
      area = (c.a1 - c.a0) * (c.b1 - c.b0);
      centre = planePoint(0.5 * (c.a0 + c.a1), 0.5 * (c.b0 + c.b1));
    } else {
      discPolygons(c, inner, outer);
      area = 0.5 * (c.b1 - c.b0) * (c.a1 * c.a1 - c.a0 * c.a0);
      // The sector's centroid, so that the estimate's first-order error
      // cancels (as the rectangle's centre does).
      const double half = 0.5 * (c.b1 - c.b0), phi = 0.5 * (c.b0 + c.b1);
      const double rho = 2.0 / 3.0 * (c.a1 * c.a1 * c.a1 - c.a0 * c.a0 * c.a0) /
                         (c.a1 * c.a1 - c.a0 * c.a0) * std::sin(half) / half;
      centre = planePoint(rho * std::cos(phi), rho * std::sin(phi));
    }

    // The box of table angles of the directions from the cell to x: exact
    // for type C; for A and B through the cone about the direction from the
    // centre out to the widest one from a vertex of the outer polygon (the
    // angle to a fixed axis is quasi-convex over a convex polygon below 90
    // degrees, so a vertex attains it).
    const Vec3d axis = normalize(x_ - centre);
    AngleBox box;
    if (distribution_.type() == PhotometricType::kC) {
      box = typeCAngleBox(outer, x_);
    } else {
      double delta = 0;
      for (const Vec3d& v : outer) {
        const Vec3d d = x_ - v;
        delta = std::max(delta, std::atan2(length(cross(axis, d)), dot(axis, d)));
      }
      box = coneAngleBox(distribution_.type(), axis, delta + kAnglePad);
    }
    IntensityRange intensity = distribution_.intensityRange(box.h0, box.h1, box.v0, box.v1);
    IntensityRange radiance{0, kInfinity};  // I / |cos theta_e|
    if (distribution_.type() == PhotometricType::kC) {
      radiance = radianceRangeTypeC(distribution_, box);
    } else if (x_.z < 0) {
      radiance = radianceRangeTypesAB(distribution_, box);
    } else {
      radiance = {0, 0};  // types A and B emit nothing upwards
    }

    // The two bounds, from the exact factors of the inner and outer polygons
    // (of their visible parts when only a part of the opening is seen).
    const Vec3d up{0, 0, 1};
    const double innerArea = polygonArea(inner), outerArea = polygonArea(outer);
    const double s = outerArea > innerArea ? (area - innerArea) / (outerArea - innerArea) : 0;
    double kInner = 0, kOuter = 0, gInner = 0, gOuter = 0;
    Vec3d estimateAxis = axis;
    if (visible_) {
      Vec3d innerPoint = centre, outerPoint = centre;
      const Factors fi = visibleFactors(inner, up, &innerPoint);
      const Factors fo = inner == outer ? fi : visibleFactors(outer, up, &outerPoint);
      if (!(fo.area > 0)) {
        c.lower = c.upper = c.estimate = 0;  // wholly hidden
        c.gapDominates = false;
        return;
      }
      kInner = fi.k;
      kOuter = fo.k;
      gInner = fi.g;
      gOuter = fo.g;
      estimateAxis = normalize(x_ - (fi.area > 0 ? innerPoint : outerPoint));
    } else {
      kInner = factorK(inner, up);
      kOuter = inner == outer ? kInner : factorK(outer, up);
      gInner = factorG(inner);
      gOuter = inner == outer ? gInner : factorG(outer);
    }
    const double lowerK = intensity.least * kInner, upperK = intensity.greatest * kOuter;
    const double lowerG = radiance.least * gInner;
    const double upperG = std::isfinite(radiance.greatest) ? radiance.greatest * gOuter : kInfinity;
    c.lower = std::max(lowerK, lowerG);
    c.upper = std::max(c.lower, std::min(upperK, upperG));
    // What of the width the polygons' gap makes (the directions' range
    // times the cell's exact factor would be the rest).
    const double gap = std::min(
        intensity.greatest * (kOuter - kInner),
        std::isfinite(radiance.greatest) ? radiance.greatest * (gOuter - gInner) : kInfinity);
    c.gapDominates = 2 * gap > c.upper - c.lower;

    // The estimate: the integrand's value in the cell's direction times the
    // cell's factor (interpolated by area between the two polygons), in the
    // basis whose interval is the narrower; clamped into the interval.
    const double iAxis = distribution_.intensity(estimateAxis);
    const double cosAxis = std::abs(estimateAxis.z);
    double estimate = iAxis * (kInner + s * (kOuter - kInner));
    if (upperG - lowerG < upperK - lowerK && cosAxis > 0)
      estimate = iAxis / cosAxis * (gInner + s * (gOuter - gInner));
    c.estimate = std::clamp(estimate, c.lower, c.upper);
  }

 private:
  // A polar cell lies between two convex polygons. A sector (rho0 = 0):
  // the fan of the chords of its arc cut into m pieces of at most pi / 64
  // (inside it), and of the tangents at their middles (around it; corners
  // at rho1 / cos(piece / 2)); the whole disc without the centre. A ring
  // cell (rho0 > 0, narrower than a quarter turn): the quadrilateral whose
  // inner side is the tangent to the circle rho0 at the middle angle and
  // whose outer side is the chord of rho1 (inside), and the one of the
  // chord of rho0 and the tangent to rho1 (around it).
  void discPolygons(const Cell& c, std::vector<Vec3d>& inner, std::vector<Vec3d>& outer) const {
    const auto at = [](double rho, double phi) {
      return planePoint(rho * std::cos(phi), rho * std::sin(phi));
    };
    const double span = c.b1 - c.b0;
    if (c.a0 == 0) {
      const bool whole = span >= 2 * kPi;
      const int pieces = std::max(1, int(std::ceil(span / (kPi / 64) - 1e-9)));
      const double cosHalf = std::cos(0.5 * span / pieces);
      if (!whole) {
        inner.push_back(planePoint(0, 0));
        outer.push_back(planePoint(0, 0));
      }
      for (int k = 0; k <= pieces - (whole ? 1 : 0); ++k) {
        const double phi = k == pieces ? c.b1 : c.b0 + span * k / pieces;
        inner.push_back(at(c.a1, phi));
        outer.push_back(at(c.a1 / cosHalf, phi));
      }
      return;
    }
    const double cosHalf = std::cos(0.5 * span);
    if (c.a0 <= c.a1 * cosHalf) {
      inner = {at(c.a0 / cosHalf, c.b0), at(c.a1, c.b0), at(c.a1, c.b1), at(c.a0 / cosHalf, c.b1)};
    }
    outer = {at(c.a0, c.b0), at(c.a1 / cosHalf, c.b0), at(c.a1 / cosHalf, c.b1), at(c.a0, c.b1)};
  }

  double factorK(const std::vector<Vec3d>& polygon, const Vec3d& up) const {
    return polygon.size() < 3 ? 0 : inverseSquareFactor(polygon, up, x_, n_);
  }
  // Lambert's factor of the face x sees (vertices reversed for the front).
  double factorG(const std::vector<Vec3d>& polygon) const {
    if (polygon.size() < 3 || x_.z == 0) return 0;
    if (faceNormal_.z > 0) return polygonFactor(polygon, faceNormal_, x_, n_);
    const std::vector<Vec3d> reversed(polygon.rbegin(), polygon.rend());
    return polygonFactor(reversed, faceNormal_, x_, n_);
  }

  // The polygon's part inside the visible pieces: its factors K and G, its
  // area, and a point of it for the estimate's direction (the parts' vertex
  // means weighted by their areas), through `centroid`.
  struct Factors {
    double k = 0, g = 0, area = 0;
  };
  Factors visibleFactors(const std::vector<Vec3d>& polygon, const Vec3d& up,
                         Vec3d* centroid) const {
    Factors f;
    Vec3d moment{0, 0, 0};
    for (const std::vector<Vec3d>& part : clippedParts(polygon, *visible_)) {
      f.k += factorK(part, up);
      f.g += factorG(part);
      const double a = polygonArea(part);
      Vec3d c{0, 0, 0};
      for (const Vec3d& v : part)
        c = c + v;
      f.area += a;
      moment = moment + (a / static_cast<double>(part.size())) * c;
    }
    if (centroid && f.area > 0) *centroid = moment / f.area;
    return f;
  }

  const PhotometricDistribution& distribution_;
  LuminousOpening opening_;
  Vec3d x_, n_, faceNormal_;
  const std::vector<VisiblePiece>* visible_ = nullptr;
};

bool onOpening(const LuminousOpening& o, const Vec3d& x) {
  if (x.z != 0) return false;
  if (o.shape == LuminousOpening::Shape::kDisc) return std::hypot(x.x, x.y) <= 0.5 * o.length;
  return std::abs(x.x) <= 0.5 * o.length && std::abs(x.y) <= 0.5 * o.width;
}

Vec3d toLocalDirection(const Frame& f, const Vec3d& d) {
  return {dot(d, f.u), dot(d, f.v), dot(d, f.w)};
}

}  // namespace

Frame luminaireFrame(const Vec3d& position, const Vec3d& aim, double spinDegrees) {
  const double scale = maxAbsComponent(aim);
  ISOLUX_CHECK(scale > 0);
  const Vec3d a = normalize(aim / scale);
  const Vec3d down{0, 0, -1};
  Vec3d u{1, 0, 0}, v{0, 1, 0};
  // The shortest rotation from (0, 0, -1) to the aim (Rodrigues), or the
  // half turn about x when they are opposite.
  const Vec3d k = cross(down, a);
  const double sine = length(k), cosine = dot(down, a);
  if (sine > 0) {
    const Vec3d axis = k / sine;
    const auto turn = [&](const Vec3d& p) {
      return p * cosine + cross(axis, p) * sine + axis * (dot(axis, p) * (1 - cosine));
    };
    u = turn(u);
    v = turn(v);
  } else if (cosine < 0) {
    v = {0, -1, 0};
  }
  // Orthonormal to rounding: w from the aim, u made perpendicular to it.
  const Vec3d w = -1.0 * a;
  u = normalize(u - w * dot(u, w));
  v = cross(w, u);
  // The spin, counterclockwise about w.
  const double s = spinDegrees * kDegree;
  const Vec3d spunU = u * std::cos(s) + v * std::sin(s);
  const Vec3d spunV = v * std::cos(s) - u * std::sin(s);
  return Frame{position, spunU, spunV, w};
}

double LuminousOpening::area() const {
  switch (shape) {
    case Shape::kRectangle:
      return length * width;
    case Shape::kDisc:
      return kPi * 0.25 * length * length;
    case Shape::kPoint:
      break;
  }
  return 0;
}

double pointModelIrradiance(const LuminaireEmitter& luminaire, const Vec3d& x, const Vec3d& n) {
  const Vec3d toCentre = luminaire.frame.origin - x;
  const double d2 = lengthSquared(toCentre);
  const double cosine = dot(n, toCentre);
  if (!(d2 > 0) || !(cosine > 0)) return 0;
  const Vec3d emitted = toLocalDirection(luminaire.frame, -1.0 * toCentre);
  return luminaire.scale * luminaire.distribution->intensity(emitted) * cosine /
         (d2 * std::sqrt(d2));
}

namespace {

// The cubature of sampling/luminaire.h, over the whole opening or over its
// part inside `visible` (then never the point model).
LuminaireIrradiance integrateOpening(const LuminaireEmitter& luminaire, const Vec3d& x,
                                     const Vec3d& n, const LuminaireSettings& settings,
                                     const std::vector<VisiblePiece>* visible) {
  ISOLUX_CHECK(luminaire.distribution != nullptr);
  ISOLUX_CHECK(settings.tolerance > 0 && settings.tolerance < 1);
  LuminaireIrradiance result;
  if (luminaire.opening.shape == LuminousOpening::Shape::kPoint) {
    result.value = result.lower = result.upper = pointModelIrradiance(luminaire, x, n);
    result.pointModel = true;
    return result;
  }
  const Vec3d local = luminaire.frame.toLocal(x);
  if (onOpening(luminaire.opening, local)) return result;  // on the emitter: nothing
  const Vec3d normal = normalize(toLocalDirection(luminaire.frame, n));
  const OpeningCubature cubature(luminaire, local, normal, visible);
  const double perArea = luminaire.scale / luminaire.opening.area();

  // The first cells, then the widest cell halved until the widths sum to
  // within the tolerance of the lower bounds (a max-heap by width).
  std::vector<Cell> heap = cubature.initialCells();
  double lower = 0, upper = 0;
  for (Cell& c : heap) {
    cubature.evaluate(c);
    lower += c.lower;
    upper += c.upper;
  }
  result.cells = heap.size();
  const auto widest = [](const Cell& a, const Cell& b) { return a.width() < b.width(); };
  std::make_heap(heap.begin(), heap.end(), widest);
  const double floor = settings.floor / perArea;
  const auto met = [&] {
    return upper - lower <= std::max(settings.tolerance * lower, floor) || upper <= 0;
  };

  // The far-field point model, where the first bound allows it.
  if (settings.allowPointModel && !visible && met()) {
    const double pointValue = pointModelIrradiance(luminaire, x, n);
    const double point = pointValue / perArea;
    if (point >= lower && point <= upper) {
      result.value = pointValue;
      result.lower = lower * perArea;
      result.upper = upper * perArea;
      result.pointModel = true;
      return result;
    }
  }
  while (!met() && result.cells < settings.maxCells) {
    std::pop_heap(heap.begin(), heap.end(), widest);
    const Cell parent = heap.back();
    heap.pop_back();
    lower -= parent.lower;
    upper -= parent.upper;
    for (Cell child : cubature.split(parent)) {
      cubature.evaluate(child);
      lower += child.lower;
      upper += child.upper;
      heap.push_back(child);
      std::push_heap(heap.begin(), heap.end(), widest);
    }
    result.cells += 2;
  }

  // The sums afresh (the running ones drift by rounding).
  double value = 0;
  lower = upper = 0;
  for (const Cell& c : heap) {
    value += c.estimate;
    lower += c.lower;
    upper += c.upper;
  }
  result.value = value * perArea;
  result.lower = lower * perArea;
  result.upper = upper * perArea;
  result.converged = met();
  return result;
}

}  // namespace

LuminaireIrradiance luminaireIrradiance(const LuminaireEmitter& luminaire, const Vec3d& x,
                                        const Vec3d& n, const LuminaireSettings& settings) {
  return integrateOpening(luminaire, x, n, settings, nullptr);
}

LuminaireIrradiance visibleLuminaireIrradiance(const LuminaireEmitter& luminaire, const Vec3d& x,
                                               const Vec3d& n,
                                               std::span<const std::vector<Vec3d>> visible,
                                               const LuminaireSettings& settings) {
  ISOLUX_CHECK(luminaire.opening.shape != LuminousOpening::Shape::kPoint);
  const std::vector<VisiblePiece> pieces = visiblePieces(visible);
  if (pieces.empty()) return {};
  return integrateOpening(luminaire, x, n, settings, &pieces);
}

void luminaireIrradianceBatch(const LuminaireEmitter& luminaire, std::span<const Vec3d> points,
                              std::span<const Vec3d> normals, const LuminaireSettings& settings,
                              std::span<LuminaireIrradiance> out) {
  ISOLUX_CHECK_EQ(points.size(), normals.size());
  ISOLUX_CHECK_EQ(points.size(), out.size());
  parallelFor(tbb::blocked_range<std::size_t>(0, points.size(), 16),
              [&](const tbb::blocked_range<std::size_t>& range) {
                for (std::size_t i = range.begin(); i < range.end(); ++i)
                  out[i] = luminaireIrradiance(luminaire, points[i], normals[i], settings);
              });
}

}  // namespace isolux
