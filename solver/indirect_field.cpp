#include "solver/indirect_field.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "core/error.h"

namespace isolux {

namespace {

Rgb channelMin(const Rgb& a, const Rgb& b) {
  return {std::min(a.r, b.r), std::min(a.g, b.g), std::min(a.b, b.b)};
}
Rgb channelMax(const Rgb& a, const Rgb& b) {
  return {std::max(a.r, b.r), std::max(a.g, b.g), std::max(a.b, b.b)};
}

// Barycentric coordinates of p in triangle (a, b, c).
std::array<double, 3> barycentric(const Vec2d& a, const Vec2d& b, const Vec2d& c, const Vec2d& p) {
  const double det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
  const double l1 = ((p.x - a.x) * (c.y - a.y) - (c.x - a.x) * (p.y - a.y)) / det;
  const double l2 = ((b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y)) / det;
  return {1 - l1 - l2, l1, l2};
}

// The nearest point of segment ab to p, as the parameter along it.
double nearestOnSegment(const Vec2d& a, const Vec2d& b, const Vec2d& p) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  if (!(len2 > 0)) return 0;
  return std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0);
}

// Crossing number, and off every edge by more than 1e-12 of the loop's
// extent (a point on a foot's edge belongs to the lit floor beside it).
bool strictlyInside(const std::vector<Vec2d>& loop, const Vec2d& p) {
  double extent = 0;
  for (const Vec2d& a : loop)
    extent = std::max({extent, std::abs(a.x - loop[0].x), std::abs(a.y - loop[0].y)});
  bool in = false;
  for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
    const Vec2d &a = loop[i], &b = loop[j];
    const double s = nearestOnSegment(a, b, p);
    const double dx = a.x + s * (b.x - a.x) - p.x, dy = a.y + s * (b.y - a.y) - p.y;
    if (dx * dx + dy * dy <= 1e-24 * extent * extent) return false;
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x)) in = !in;
  }
  return in;
}

}  // namespace

IndirectField::IndirectField(const ElementMesh& mesh, std::size_t surface,
                             std::span<const Rgb> elementValues) {
  const auto elements = mesh.elementsOf(surface);
  if (elements.empty()) return;
  const std::size_t first = mesh.firstElement[surface];
  frame_ = Frame::fromNormal(elements[0].centroid, mesh.normals[surface]);

  // Local vertices, and the area-weighted average at each.
  std::map<int, int> local;
  std::vector<Rgb> weighted;
  std::vector<double> weights;
  lower_ = upper_ = elementValues[first];
  for (std::size_t k = 0; k < elements.size(); ++k) {
    const RadiosityElement& e = elements[k];
    const Rgb& value = elementValues[first + k];
    lower_ = channelMin(lower_, value);
    upper_ = channelMax(upper_, value);
    std::array<int, 3> t{};
    for (int c = 0; c < 3; ++c) {
      const auto [it, added] = local.emplace(e.vertices[c], static_cast<int>(points_.size()));
      if (added) {
        const Vec3d q = frame_.toLocal(mesh.vertices[static_cast<std::size_t>(e.vertices[c])]);
        points_.push_back({q.x, q.y});
        weighted.push_back({});
        weights.push_back(0);
      }
      t[c] = it->second;
      weighted[static_cast<std::size_t>(t[c])] =
          weighted[static_cast<std::size_t>(t[c])] + value * e.area;
      weights[static_cast<std::size_t>(t[c])] += e.area;
    }
    triangles_.push_back(t);
  }
  if (surface < mesh.darkFeet.size()) addDarkFeet(mesh.darkFeet[surface]);
  values_.resize(points_.size());
  for (std::size_t v = 0; v < points_.size(); ++v)
    values_[v] = weighted[v] * (1 / weights[v]);

  // The estimate: the element's value against the field at its centroid.
  for (std::size_t k = 0; k < elements.size(); ++k) {
    const auto& t = triangles_[k];
    const Rgb mean =
        (values_[static_cast<std::size_t>(t[0])] + values_[static_cast<std::size_t>(t[1])] +
         values_[static_cast<std::size_t>(t[2])]) *
        (1.0 / 3.0);
    errorEstimate_ =
        std::max(errorEstimate_, std::abs(luminance(mean) - luminance(elementValues[first + k])));
  }

  buildBuckets();
}

IndirectField::IndirectField(const Frame& frame, std::vector<Vec2d> points, std::vector<Rgb> values,
                             std::vector<std::array<int, 3>> triangles,
                             std::span<const std::vector<Vec3d>> darkFeet, double errorEstimate)
    : frame_(frame),
      points_(std::move(points)),
      values_(std::move(values)),
      triangles_(std::move(triangles)),
      errorEstimate_(errorEstimate) {
  ISOLUX_CHECK_EQ(points_.size(), values_.size());
  if (triangles_.empty()) return;
  lower_ = upper_ = values_[0];
  for (const Rgb& v : values_) {
    lower_ = channelMin(lower_, v);
    upper_ = channelMax(upper_, v);
  }
  addDarkFeet(darkFeet);
  buildBuckets();
}

void IndirectField::addDarkFeet(std::span<const std::vector<Vec3d>> feet) {
  for (const std::vector<Vec3d>& foot : feet) {
    std::vector<Vec2d>& loop = dark_.emplace_back();
    for (const Vec3d& p : foot) {
      const Vec3d q = frame_.toLocal(p);
      loop.push_back({q.x, q.y});
    }
    lower_ = channelMin(lower_, Rgb{});
  }
}

void IndirectField::buildBuckets() {
  // Buckets: about one triangle per cell on a uniform mesh.
  Vec2d lo{1e300, 1e300}, hi{-1e300, -1e300};
  for (const Vec2d& p : points_) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  const double side = std::max(hi.x - lo.x, hi.y - lo.y);
  const int cells =
      std::max(1, static_cast<int>(std::sqrt(static_cast<double>(triangles_.size()))));
  cellsU_ = std::max(1, static_cast<int>(std::ceil(cells * (hi.x - lo.x) / side)));
  cellsV_ = std::max(1, static_cast<int>(std::ceil(cells * (hi.y - lo.y) / side)));
  lowerCorner_ = lo;
  cellSize_ = {std::max((hi.x - lo.x) / cellsU_, 1e-300),
               std::max((hi.y - lo.y) / cellsV_, 1e-300)};
  buckets_.resize(static_cast<std::size_t>(cellsU_) * static_cast<std::size_t>(cellsV_));
  auto cellOf = [&](double x, double origin, double size, int count) {
    return std::clamp(static_cast<int>(std::floor((x - origin) / size)), 0, count - 1);
  };
  for (std::size_t k = 0; k < triangles_.size(); ++k) {
    Vec2d tlo{1e300, 1e300}, thi{-1e300, -1e300};
    for (int c : triangles_[k]) {
      const Vec2d& p = points_[static_cast<std::size_t>(c)];
      tlo = {std::min(tlo.x, p.x), std::min(tlo.y, p.y)};
      thi = {std::max(thi.x, p.x), std::max(thi.y, p.y)};
    }
    const int u0 = cellOf(tlo.x, lo.x, cellSize_.x, cellsU_),
              u1 = cellOf(thi.x, lo.x, cellSize_.x, cellsU_);
    const int v0 = cellOf(tlo.y, lo.y, cellSize_.y, cellsV_),
              v1 = cellOf(thi.y, lo.y, cellSize_.y, cellsV_);
    for (int v = v0; v <= v1; ++v)
      for (int u = u0; u <= u1; ++u)
        buckets_[static_cast<std::size_t>(v) * static_cast<std::size_t>(cellsU_) +
                 static_cast<std::size_t>(u)]
            .push_back(k);
  }
}

Rgb IndirectField::interpolate(std::size_t triangle, const Vec2d& p, bool clamp) const {
  const auto& t = triangles_[triangle];
  const Vec2d& a = points_[static_cast<std::size_t>(t[0])];
  const Vec2d& b = points_[static_cast<std::size_t>(t[1])];
  const Vec2d& c = points_[static_cast<std::size_t>(t[2])];
  Vec2d q = p;
  if (clamp) {
    // The nearest point of the triangle's boundary (p lies outside it).
    double best = std::numeric_limits<double>::infinity();
    const Vec2d corners[3] = {a, b, c};
    for (int e = 0; e < 3; ++e) {
      const Vec2d& u = corners[e];
      const Vec2d& w = corners[(e + 1) % 3];
      const double s = nearestOnSegment(u, w, p);
      const Vec2d r{u.x + s * (w.x - u.x), u.y + s * (w.y - u.y)};
      const double d = (r.x - p.x) * (r.x - p.x) + (r.y - p.y) * (r.y - p.y);
      if (d < best) best = d, q = r;
    }
  }
  auto l = barycentric(a, b, c, q);
  for (double& x : l)
    x = std::clamp(x, 0.0, 1.0);  // rounding at the nearest point
  const double sum = l[0] + l[1] + l[2];
  return (values_[static_cast<std::size_t>(t[0])] * l[0] +
          values_[static_cast<std::size_t>(t[1])] * l[1] +
          values_[static_cast<std::size_t>(t[2])] * l[2]) *
         (1 / sum);
}

Rgb IndirectField::channelsAt(const Vec3d& point) const {
  if (triangles_.empty()) return {};
  const Vec3d q = frame_.toLocal(point);
  const Vec2d p{q.x, q.y};
  for (const std::vector<Vec2d>& foot : dark_)
    if (strictlyInside(foot, p)) return {};
  // The triangle of the bucket that holds p most surely (largest smallest
  // barycentric coordinate); inside means that one is >= 0 up to rounding.
  const int u = std::clamp(static_cast<int>(std::floor((p.x - lowerCorner_.x) / cellSize_.x)), 0,
                           cellsU_ - 1);
  const int v = std::clamp(static_cast<int>(std::floor((p.y - lowerCorner_.y) / cellSize_.y)), 0,
                           cellsV_ - 1);
  const auto& candidates =
      buckets_[static_cast<std::size_t>(v) * static_cast<std::size_t>(cellsU_) +
               static_cast<std::size_t>(u)];
  double bestInside = -std::numeric_limits<double>::infinity();
  std::size_t best = 0;
  for (std::size_t k : candidates) {
    const auto& t = triangles_[k];
    const auto l = barycentric(points_[static_cast<std::size_t>(t[0])],
                               points_[static_cast<std::size_t>(t[1])],
                               points_[static_cast<std::size_t>(t[2])], p);
    const double m = std::min({l[0], l[1], l[2]});
    if (m > bestInside) bestInside = m, best = k;
  }
  if (bestInside >= -1e-9) return interpolate(best, p, false);

  // Outside every element of the bucket: the nearest element over all (the
  // lowest index among equals), searched in rings of buckets around p's
  // until no bucket further out can hold a nearer one (a scan of every
  // triangle took 38% of the Cornell box's solve: its floor's 129k written
  // cells read the field next to the blocks' feet).
  double nearest = std::numeric_limits<double>::infinity();
  auto consider = [&](std::size_t k) {
    const auto& t = triangles_[k];
    double d = std::numeric_limits<double>::infinity();
    for (int e = 0; e < 3; ++e) {
      const Vec2d& a = points_[static_cast<std::size_t>(t[e])];
      const Vec2d& b = points_[static_cast<std::size_t>(t[(e + 1) % 3])];
      const double s = nearestOnSegment(a, b, p);
      const double dx = a.x + s * (b.x - a.x) - p.x, dy = a.y + s * (b.y - a.y) - p.y;
      d = std::min(d, dx * dx + dy * dy);
    }
    if (d < nearest || (d == nearest && k < best)) nearest = d, best = k;
  };
  for (int r = 0;; ++r) {
    const int u0 = u - r, u1 = u + r, v0 = v - r, v1 = v + r;
    for (int j = std::max(v0, 0); j <= std::min(v1, cellsV_ - 1); ++j)
      for (int i = std::max(u0, 0); i <= std::min(u1, cellsU_ - 1); ++i) {
        if (i != u0 && i != u1 && j != v0 && j != v1) continue;  // inside: an earlier ring
        for (std::size_t k :
             buckets_[static_cast<std::size_t>(j) * static_cast<std::size_t>(cellsU_) +
                      static_cast<std::size_t>(i)])
          consider(k);
      }
    // Every triangle not seen yet lies beyond the ring's rectangle, on a
    // side that is not the grid's edge: at least this far from p.
    double reach = std::numeric_limits<double>::infinity();
    if (u0 > 0) reach = std::min(reach, p.x - (lowerCorner_.x + u0 * cellSize_.x));
    if (u1 < cellsU_ - 1) reach = std::min(reach, lowerCorner_.x + (u1 + 1) * cellSize_.x - p.x);
    if (v0 > 0) reach = std::min(reach, p.y - (lowerCorner_.y + v0 * cellSize_.y));
    if (v1 < cellsV_ - 1) reach = std::min(reach, lowerCorner_.y + (v1 + 1) * cellSize_.y - p.y);
    if (reach == std::numeric_limits<double>::infinity() || nearest < reach * reach) break;
  }
  return interpolate(best, p, true);
}

}  // namespace isolux
