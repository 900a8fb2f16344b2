// Isolux lines traced on the cells' own interpolants (solver/isolines.h).
#include "solver/isolines.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <unordered_map>
#include <utility>

#include "core/error.h"
#include "core/parallel.h"
#include "core/quadratic.h"

namespace isolux {

namespace {

using Param = std::array<double, 2>;  // (r, s)

// A polynomial of degree at most 2 in each of r and s: sum c[i][j] r^i s^j.
// Every cell's interpolant lies in that space (a quadratic triangle's too),
// so it is fixed by its values on the 3 x 3 lattice {0, 1/2, 1}^2.
struct Q2 {
  double c[3][3] = {};

  double value(double r, double s) const {
    double out = 0;
    for (int i = 2; i >= 0; --i)
      out = out * r + (c[i][0] + s * (c[i][1] + s * c[i][2]));
    return out;
  }
  Param gradient(double r, double s) const {
    double pr = 0, ps = 0;
    for (int j = 2; j >= 0; --j)
      pr = pr * s + (c[1][j] + 2 * r * c[2][j]);
    for (int i = 2; i >= 0; --i)
      ps = ps * r + (c[i][1] + 2 * s * c[i][2]);
    return {pr, ps};
  }
  // (P_rr, P_rs, P_ss)
  std::array<double, 3> hessian(double r, double s) const {
    const double prr = 2 * (c[2][0] + s * c[2][1] + s * s * c[2][2]);
    const double pss = 2 * (c[0][2] + r * c[1][2] + r * r * c[2][2]);
    const double prs = c[1][1] + 2 * r * c[2][1] + 2 * s * c[1][2] + 4 * r * s * c[2][2];
    return {prr, prs, pss};
  }
};

constexpr double kLattice[3] = {0, 0.5, 1};
// The 1D Lagrange basis on {0, 1/2, 1} as monomials: L_a(t) = sum_k kBasis[a][k] t^k.
constexpr double kBasis[3][3] = {{1, -3, 2}, {0, 4, -4}, {0, -1, 2}};

// The polynomial whose lattice values are f[a][b] = P(kLattice[a], kLattice[b]).
Q2 fromLattice(const double (&f)[3][3]) {
  Q2 q;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l)
          q.c[k][l] += f[a][b] * kBasis[a][k] * kBasis[b][l];
  return q;
}

// The Bernstein coefficients of q over [0, 1]^2 bound its range there (and
// so over a triangle inside it): a cell whose bounds exclude a level has no
// line of it.
std::pair<double, double> bernsteinRange(const Q2& q) {
  // Monomial to Bernstein of degree 2: b0 = c0, b1 = c0 + c1/2, b2 = c0 + c1 + c2.
  const auto toBernstein = [](double c0, double c1, double c2) {
    return std::array<double, 3>{c0, c0 + c1 / 2, c0 + c1 + c2};
  };
  double rows[3][3];  // Bernstein in s, monomial in r
  for (int i = 0; i < 3; ++i) {
    const auto b = toBernstein(q.c[i][0], q.c[i][1], q.c[i][2]);
    for (int j = 0; j < 3; ++j)
      rows[i][j] = b[static_cast<std::size_t>(j)];
  }
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (int j = 0; j < 3; ++j) {
    const auto b = toBernstein(rows[0][j], rows[1][j], rows[2][j]);
    for (double v : b) {
      low = std::min(low, v);
      high = std::max(high, v);
    }
  }
  return {low, high};
}

// The weights of a cell's nodes at (r, s): VTK's shape functions, exactly 0
// or 1 at the lattice points that are nodes, so that a node's value is
// reproduced bit for bit.
std::array<double, 9> shapeWeights(IsolineCellType type, double r, double s) {
  std::array<double, 9> w{};
  const auto lagrange = [](double t) {
    return std::array<double, 3>{(2 * t - 1) * (t - 1), 4 * t * (1 - t), t * (2 * t - 1)};
  };
  switch (type) {
    case IsolineCellType::kBilinearQuad:
      w = {(1 - r) * (1 - s), r * (1 - s), r * s, (1 - r) * s};
      break;
    case IsolineCellType::kBiquadraticQuad: {
      const auto a = lagrange(r), b = lagrange(s);
      // VTK_BIQUADRATIC_QUAD: corners, edge midpoints (s=0, r=1, s=1, r=0), centre.
      w = {a[0] * b[0], a[2] * b[0], a[2] * b[2], a[0] * b[2], a[1] * b[0],
           a[2] * b[1], a[1] * b[2], a[0] * b[1], a[1] * b[1]};
      break;
    }
    case IsolineCellType::kLinearTriangle:
      w = {1 - r - s, r, s};
      break;
    case IsolineCellType::kQuadraticTriangle: {
      const double l0 = 1 - r - s, l1 = r, l2 = s;
      w = {l0 * (2 * l0 - 1), l1 * (2 * l1 - 1), l2 * (2 * l2 - 1),
           4 * l0 * l1,       4 * l1 * l2,       4 * l2 * l0};
      break;
    }
  }
  return w;
}

bool isQuad(IsolineCellType type) {
  return type == IsolineCellType::kBilinearQuad || type == IsolineCellType::kBiquadraticQuad;
}

// A cell's value and position polynomials in its parametric coordinates.
struct CellPolynomials {
  Q2 value;
  std::array<Q2, 3> position;
  double lattice[3][3] = {};  // the values on the lattice (nodes exactly)
  Vec3d latticeX[3][3] = {};  // the positions there
  double scale = 0;           // the largest |value| on the lattice
};

CellPolynomials polynomialsOf(const IsolineCell& cell, std::span<const Vec3d> points,
                              std::span<const double> values) {
  CellPolynomials p;
  const int n = nodeCount(cell.type);
  double px[3][3], py[3][3], pz[3][3];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const auto w = shapeWeights(cell.type, kLattice[a], kLattice[b]);
      double v = 0;
      Vec3d x{0, 0, 0};
      for (int k = 0; k < n; ++k) {
        const std::size_t node = static_cast<std::size_t>(cell.nodes[static_cast<std::size_t>(k)]);
        const double weight = w[static_cast<std::size_t>(k)];
        if (weight == 0) continue;  // exact node values, and no 0 x inf
        v += weight * values[node];
        x = x + weight * points[node];
      }
      p.lattice[a][b] = v;
      p.latticeX[a][b] = x;
      px[a][b] = x.x;
      py[a][b] = x.y;
      pz[a][b] = x.z;
      p.scale = std::max(p.scale, std::abs(v));
    }
  p.value = fromLattice(p.lattice);
  p.position = {fromLattice(px), fromLattice(py), fromLattice(pz)};
  return p;
}

bool inDomain(IsolineCellType type, const Param& x, double slack = 0) {
  if (x[0] < -slack || x[1] < -slack) return false;
  if (isQuad(type)) return x[0] <= 1 + slack && x[1] <= 1 + slack;
  return x[0] + x[1] <= 1 + slack;
}

// The cell's edges: corner lattice indices (a, b) of start and end, in
// VTK's node order (quads 0-1, 1-2, 2-3, 3-0; triangles 0-1, 1-2, 2-0).
struct EdgeShape {
  int cornerFrom, cornerTo;  // local corner node indices
  int from[2], to[2];        // lattice indices of the ends (the middle is their mean)
  Param outward;             // outward normal in (r, s), not unit for the hypotenuse
};
constexpr EdgeShape kQuadEdges[4] = {{0, 1, {0, 0}, {2, 0}, {0, -1}},
                                     {1, 2, {2, 0}, {2, 2}, {1, 0}},
                                     {2, 3, {2, 2}, {0, 2}, {0, 1}},
                                     {3, 0, {0, 2}, {0, 0}, {-1, 0}}};
constexpr EdgeShape kTriangleEdges[3] = {{0, 1, {0, 0}, {2, 0}, {0, -1}},
                                         {1, 2, {2, 0}, {0, 2}, {1, 1}},
                                         {2, 0, {0, 2}, {0, 0}, {-1, 0}}};

// Two cells agree on an edge when its values and middle differ by at most
// this, relative to the values and to the edge's length: rounding.
constexpr double kAgreement = 1e-12;

// One edge of the mesh as a level sees it: its canonical values (from the
// lexicographically first corner to the other) and its crossings, shared by the cells on
// both sides that agree on those values.
struct EdgeRecord {
  double values[3];
  Vec3d middle;             // the edge's midpoint (its node, or the corners' mean)
  std::vector<double> tau;  // canonical parameter of each crossing, increasing
  std::vector<int> crossing;
};

// An edge by its two corners' positions, in lexicographic order: nodes
// doubled at one place (a shadowed receiver's, across the faces of its
// discontinuity mesh) are one edge, joined where their values agree.
using EdgeKey = std::array<double, 6>;
struct EdgeKeyHash {
  std::size_t operator()(const EdgeKey& k) const {
    std::size_t h = 0;
    for (double v : k)
      h = h * 1000003u ^ std::hash<double>()(v);
    return h;
  }
};

bool lexicographicallyBefore(const Vec3d& a, const Vec3d& b) {
  return std::array<double, 3>{a.x, a.y, a.z} < std::array<double, 3>{b.x, b.y, b.z};
}

// The crossings of g0 + B tau + C tau^2 (the edge's quadratic through g0, gm,
// g1 at 0, 1/2, 1) in [0, 1]. Signs decide how many: one where g0 and g1
// differ in sign (a value equal to the level counts as above it), else none
// or two strictly inside.
std::vector<double> edgeRoots(double g0, double gm, double g1) {
  std::vector<double> out;
  const double scale = std::max({std::abs(g0), std::abs(gm), std::abs(g1)});
  if (scale == 0) return out;
  const double a = (2 * g0 - 4 * gm + 2 * g1) / scale, b = (-3 * g0 + 4 * gm - g1) / scale,
               c = g0 / scale;
  const QuadraticRoots roots = solveQuadratic(a, b, c, 1e-13);
  const bool below0 = g0 < 0, below1 = g1 < 0;
  if (below0 != below1) {
    // Exactly one root in [0, 1]: the one nearest to it, clamped.
    double best = 0.5, distance = std::numeric_limits<double>::infinity();
    for (int k = 0; k < roots.count; ++k) {
      const double t = roots.root[k];
      const double d = t < 0 ? -t : (t > 1 ? t - 1 : 0);
      if (d < distance) {
        distance = d;
        best = std::clamp(t, 0.0, 1.0);
      }
    }
    if (roots.count == 0) best = g0 / (g0 - g1);  // only by rounding: the chord's root
    out.push_back(best);
  } else if (roots.count == 2) {
    double t0 = std::min(roots.root[0], roots.root[1]), t1 = std::max(roots.root[0], roots.root[1]);
    if (t0 > 0 && t1 < 1 && t1 > t0) out = {t0, t1};  // a double root touches: no crossing
  }
  return out;
}

struct Crossing {
  Vec3d x;
};

struct Segment {
  int surfaceId = 0;
  std::vector<Vec3d> points;
  int start = -1, end = -1;  // crossing ids; -1 for a closed curve inside one cell
  bool closed = false;
};

// One level over every cell: the pieces in the cells, then joined.
class LevelTracer {
 public:
  LevelTracer(std::span<const Vec3d> points, std::span<const double> values,
              std::span<const IsolineCell> cells, std::span<const CellPolynomials> polynomials,
              double level, double chordTolerance)
      : points_(points),
        values_(values),
        cells_(cells),
        polynomials_(polynomials),
        level_(level),
        tolerance_(chordTolerance) {}

  std::vector<Isoline> trace(IsolineStats& stats);

 private:
  struct CellCrossing {
    Param at;
    int id;
    bool entering;
  };

  void traceCell(std::size_t c);
  std::vector<CellCrossing> crossingsOf(std::size_t c, const CellPolynomials& p);
  std::optional<std::vector<Param>> follow(const CellPolynomials& p, IsolineCellType type,
                                           Param from, std::vector<CellCrossing>& exits,
                                           int* exitIndex);
  bool project(const CellPolynomials& p, Param& x) const;
  void closedCurves(std::size_t c, const CellPolynomials& p);
  Vec3d positionOf(const CellPolynomials& p, const Param& x) const {
    return {p.position[0].value(x[0], x[1]), p.position[1].value(x[0], x[1]),
            p.position[2].value(x[0], x[1])};
  }
  std::vector<Isoline> join() const;

  std::span<const Vec3d> points_;
  std::span<const double> values_;
  std::span<const IsolineCell> cells_;
  std::span<const CellPolynomials> polynomials_;
  double level_, tolerance_;

  std::unordered_map<EdgeKey, std::vector<EdgeRecord>, EdgeKeyHash> edges_;
  std::vector<Crossing> crossings_;
  std::vector<Segment> segments_;
  long long failures_ = 0;
};

std::vector<Isoline> LevelTracer::trace(IsolineStats& stats) {
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    const auto [low, high] = bernsteinRange(polynomials_[c].value);
    if (level_ < low || level_ > high) continue;
    traceCell(c);
  }
  stats.segments += static_cast<long long>(segments_.size());
  stats.failures += failures_;
  return join();
}

// The crossings on the cell's edges, each a crossing of the mesh shared
// with the neighbour that agrees on the edge.
std::vector<LevelTracer::CellCrossing> LevelTracer::crossingsOf(std::size_t c,
                                                                const CellPolynomials& p) {
  const IsolineCell& cell = cells_[c];
  const std::span<const EdgeShape> shapes = isQuad(cell.type)
                                                ? std::span<const EdgeShape>(kQuadEdges)
                                                : std::span<const EdgeShape>(kTriangleEdges);
  std::vector<CellCrossing> out;
  for (const EdgeShape& e : shapes) {
    const Vec3d& x0 =
        points_[static_cast<std::size_t>(cell.nodes[static_cast<std::size_t>(e.cornerFrom)])];
    const Vec3d& x1 =
        points_[static_cast<std::size_t>(cell.nodes[static_cast<std::size_t>(e.cornerTo)])];
    const bool reversed = lexicographicallyBefore(x1, x0);
    const int mid[2] = {(e.from[0] + e.to[0]) / 2, (e.from[1] + e.to[1]) / 2};
    double v[3] = {p.lattice[e.from[0]][e.from[1]], p.lattice[mid[0]][mid[1]],
                   p.lattice[e.to[0]][e.to[1]]};
    Vec3d x[3] = {p.latticeX[e.from[0]][e.from[1]], p.latticeX[mid[0]][mid[1]],
                  p.latticeX[e.to[0]][e.to[1]]};
    if (reversed) {
      std::swap(v[0], v[2]);
      std::swap(x[0], x[2]);
    }
    // Shared with a neighbour that agrees on the edge's three values and
    // its middle, to rounding: a linear cell's middle is its corners' mean,
    // a biquadratic neighbour's the node written there, which may differ in
    // the last bit (a real jump is many orders larger).
    std::vector<EdgeRecord>& records = edges_[{x[0].x, x[0].y, x[0].z, x[2].x, x[2].y, x[2].z}];
    const double valueRounding =
        kAgreement * std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2])});
    const double positionRounding = kAgreement * length(x[2] - x[0]);
    const EdgeRecord* record = nullptr;
    for (const EdgeRecord& r : records)
      if (std::abs(r.values[0] - v[0]) <= valueRounding &&
          std::abs(r.values[1] - v[1]) <= valueRounding &&
          std::abs(r.values[2] - v[2]) <= valueRounding &&
          length(r.middle - x[1]) <= positionRounding)
        record = &r;
    if (!record) {
      EdgeRecord r{
          {v[0], v[1], v[2]}, x[1], edgeRoots(v[0] - level_, v[1] - level_, v[2] - level_), {}};
      for (double t : r.tau) {
        const double l0 = (2 * t - 1) * (t - 1), lm = 4 * t * (1 - t), l1 = t * (2 * t - 1);
        r.crossing.push_back(static_cast<int>(crossings_.size()));
        crossings_.push_back({l0 * x[0] + lm * x[1] + l1 * x[2]});
      }
      records.push_back(std::move(r));
      record = &records.back();
    }
    const Param from = {kLattice[e.from[0]], kLattice[e.from[1]]},
                to = {kLattice[e.to[0]], kLattice[e.to[1]]};
    for (std::size_t k = 0; k < record->tau.size(); ++k) {
      const double t = reversed ? 1 - record->tau[k] : record->tau[k];
      const Param at = {from[0] + t * (to[0] - from[0]), from[1] + t * (to[1] - from[1])};
      // The tangent (-P_s, P_r) keeps the higher values on its right; it
      // enters where it points against the outward normal.
      const Param g = p.value.gradient(at[0], at[1]);
      const double inward = -(-g[1] * e.outward[0] + g[0] * e.outward[1]);
      out.push_back({at, record->crossing[k], inward > 0});
    }
  }
  return out;
}

// Newton along the gradient onto P = level. False if it does not converge.
bool LevelTracer::project(const CellPolynomials& p, Param& x) const {
  const double tiny = 1e-14 * std::max(p.scale, std::abs(level_));
  for (int iteration = 0; iteration < 40; ++iteration) {
    const double g = p.value.value(x[0], x[1]) - level_;
    const Param d = p.value.gradient(x[0], x[1]);
    const double norm2 = d[0] * d[0] + d[1] * d[1];
    if (!(norm2 > 0)) return false;
    const double step0 = g * d[0] / norm2, step1 = g * d[1] / norm2;
    x[0] -= step0;
    x[1] -= step1;
    if (std::abs(g) <= tiny || std::abs(step0) + std::abs(step1) < 1e-15) {
      const double after = p.value.value(x[0], x[1]) - level_;
      return std::abs(after) <= 1e-12 * std::max(p.scale, std::abs(level_));
    }
  }
  return false;
}

// The curvature of the level curve of q through `at`, in parametric units.
double curvature(const Q2& q, const Param& at) {
  const Param g = q.gradient(at[0], at[1]);
  const double norm = std::hypot(g[0], g[1]);
  const auto [prr, prs, pss] = q.hessian(at[0], at[1]);
  return std::abs(g[1] * g[1] * prr - 2 * g[0] * g[1] * prs + g[0] * g[0] * pss) /
         (norm * norm * norm);
}

// The distance from q to the segment [a, b].
double distanceToSegment(const Param& q, const Param& a, const Param& b) {
  const Param ab = {b[0] - a[0], b[1] - a[1]}, aq = {q[0] - a[0], q[1] - a[1]};
  const double length2 = ab[0] * ab[0] + ab[1] * ab[1];
  const double t =
      length2 > 0 ? std::clamp((aq[0] * ab[0] + aq[1] * ab[1]) / length2, 0.0, 1.0) : 0;
  return std::hypot(aq[0] - t * ab[0], aq[1] - t * ab[1]);
}

// From `from` (on the level) along the tangent until the curve leaves the
// cell at one of `exits`; the points after `from`, the last the exit. None if
// the trace loses the curve. With no exits (a closed curve), until it comes
// back to `from`. Each step's chord is within the tolerance of the curve, so
// the exit the curve passes is that close to the chord; another piece's exit
// is farther (the branches of a saddle are at least their curvature radius
// apart, and the step is a quarter of it).
std::optional<std::vector<Param>> LevelTracer::follow(const CellPolynomials& p,
                                                      IsolineCellType type, Param from,
                                                      std::vector<CellCrossing>& exits,
                                                      int* exitIndex) {
  std::vector<Param> out;
  Param x = from;
  // A straight curve crosses a cell in one step (a quad's diagonal is 1.41).
  const double maxStep = 1.5, minStep = 1e-9;
  const double near = 4 * tolerance_ + 1e-9;
  double travelled = 0;
  for (int steps = 0; steps < 100000; ++steps) {
    const Param g = p.value.gradient(x[0], x[1]);
    const double norm = std::hypot(g[0], g[1]);
    if (!(norm > 0)) return std::nullopt;
    const Param tangent = {-g[1] / norm, g[0] / norm};
    // The chord of a step h is within h^2 kappa / 8 of the curve, kappa the
    // largest curvature along it: bounded at both ends below.
    const auto stepFor = [&](const Param& at) {
      const double kappa = curvature(p.value, at);
      return kappa > 0 ? std::min({maxStep, std::sqrt(8 * tolerance_ / kappa), 0.25 / kappa})
                       : maxStep;
    };
    double h = stepFor(x);
    // Predict along the tangent, correct onto the level; halve the step
    // until the correction stays close and keeps the direction.
    Param y{};
    bool accepted = false;
    while (h >= minStep) {
      y = {x[0] + h * tangent[0], x[1] + h * tangent[1]};
      if (project(p, y)) {
        const Param gy = p.value.gradient(y[0], y[1]);
        const double ny = std::hypot(gy[0], gy[1]);
        const double turn = (-gy[1] * tangent[0] + gy[0] * tangent[1]) / ny;
        const double moved = std::hypot(y[0] - x[0], y[1] - x[1]);
        if (turn > 0.7 && moved <= 1.5 * h && moved <= stepFor(y)) {
          accepted = true;
          break;
        }
      }
      h /= 2;
    }
    if (!accepted) return std::nullopt;
    const bool outside = !inDomain(type, y);
    if (exits.empty()) {
      if (outside) return std::nullopt;  // an open curve
      if (travelled > 2 * h && distanceToSegment(from, x, y) <= near) {
        out.push_back(from);
        return out;
      }
    } else {
      // The exit nearest to this step's chord: passed if it is on it, or if
      // the step left the cell.
      int nearest = -1;
      double nearestDistance = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < exits.size(); ++k) {
        const double d = distanceToSegment(exits[k].at, x, y);
        if (d < nearestDistance) {
          nearestDistance = d;
          nearest = static_cast<int>(k);
        }
      }
      if (nearestDistance <= near || (outside && nearestDistance <= 10 * near)) {
        out.push_back(exits[static_cast<std::size_t>(nearest)].at);
        *exitIndex = nearest;
        return out;
      }
      if (outside) return std::nullopt;
    }
    travelled += std::hypot(y[0] - x[0], y[1] - x[1]);
    out.push_back(y);
    x = y;
  }
  return std::nullopt;
}

void LevelTracer::traceCell(std::size_t c) {
  const CellPolynomials& p = polynomials_[c];
  const IsolineCell& cell = cells_[c];
  std::vector<CellCrossing> all = crossingsOf(c, p);
  std::vector<CellCrossing> exits;
  for (const CellCrossing& k : all)
    if (!k.entering) exits.push_back(k);
  for (const CellCrossing& entry : all) {
    if (!entry.entering) continue;
    int exitIndex = -1;
    const std::optional<std::vector<Param>> path =
        follow(p, cell.type, entry.at, exits, &exitIndex);
    if (!path || exitIndex < 0) {
      ++failures_;
      continue;
    }
    const CellCrossing exit = exits[static_cast<std::size_t>(exitIndex)];
    exits.erase(exits.begin() + exitIndex);
    Segment segment;
    segment.surfaceId = cell.surfaceId;
    segment.start = entry.id;
    segment.end = exit.id;
    segment.points.push_back(crossings_[static_cast<std::size_t>(entry.id)].x);
    for (std::size_t k = 0; k + 1 < path->size(); ++k)
      segment.points.push_back(positionOf(p, (*path)[k]));
    segment.points.push_back(crossings_[static_cast<std::size_t>(exit.id)].x);
    segments_.push_back(std::move(segment));
  }
  if (cell.type == IsolineCellType::kBiquadraticQuad ||
      cell.type == IsolineCellType::kQuadraticTriangle)
    closedCurves(c, p);
}

// Curves that close inside the cell surround an interior extremum of its
// polynomial (a bilinear or linear one has none): from each extremum beyond
// the level, along a parametric axis to the level, then round the curve. A
// start that reaches the cell's boundary lies on an open curve, traced from
// the edges already.
void LevelTracer::closedCurves(std::size_t c, const CellPolynomials& p) {
  const IsolineCell& cell = cells_[c];
  std::vector<Param> extrema;
  const Param seeds[5] = {{0.5, 0.5}, {0.25, 0.25}, {0.75, 0.25}, {0.25, 0.75}, {0.75, 0.75}};
  for (Param x : seeds) {
    if (!inDomain(cell.type, x)) x = {x[0] / 2, x[1] / 2};
    bool converged = false;
    for (int iteration = 0; iteration < 30 && !converged; ++iteration) {
      const Param g = p.value.gradient(x[0], x[1]);
      const auto [prr, prs, pss] = p.value.hessian(x[0], x[1]);
      const double det = prr * pss - prs * prs;
      if (det == 0) break;
      const Param step = {(pss * g[0] - prs * g[1]) / det, (prr * g[1] - prs * g[0]) / det};
      x = {x[0] - step[0], x[1] - step[1]};
      converged = std::abs(step[0]) + std::abs(step[1]) < 1e-13;
      if (!inDomain(cell.type, x, 0.5)) break;
    }
    if (!converged || !inDomain(cell.type, x)) continue;
    const auto [prr, prs, pss] = p.value.hessian(x[0], x[1]);
    if (prr * pss - prs * prs <= 0) continue;  // a saddle: no closed curve
    bool known = false;
    for (const Param& e : extrema)
      known = known || std::hypot(e[0] - x[0], e[1] - x[1]) < 1e-9;
    if (!known) extrema.push_back(x);
  }
  std::vector<std::vector<Param>> loops;
  for (const Param& centre : extrema) {
    const double offset = p.value.value(centre[0], centre[1]) - level_;
    const auto [prr, prs, pss] = p.value.hessian(centre[0], centre[1]);
    if ((prr < 0) != (offset > 0)) continue;  // a maximum below the level, a minimum above
    // Inside a curve already traced round another extremum: the same curve.
    bool enclosed = false;
    for (const std::vector<Param>& loop : loops) {
      bool inside = false;
      for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++)
        if ((loop[i][1] > centre[1]) != (loop[j][1] > centre[1]) &&
            centre[0] <
                (loop[j][0] - loop[i][0]) * (centre[1] - loop[i][1]) / (loop[j][1] - loop[i][1]) +
                    loop[i][0])
          inside = !inside;
      enclosed = enclosed || inside;
    }
    if (enclosed) continue;
    // Along +r from the centre: P(r, s_c) - level is quadratic in r.
    const double s = centre[1];
    const double a = p.value.c[2][0] + s * (p.value.c[2][1] + s * p.value.c[2][2]);
    const double b = p.value.c[1][0] + s * (p.value.c[1][1] + s * p.value.c[1][2]);
    const double c0 = p.value.c[0][0] + s * (p.value.c[0][1] + s * p.value.c[0][2]) - level_;
    const double scale = std::max({std::abs(a), std::abs(b), std::abs(c0)});
    const QuadraticRoots roots = solveQuadratic(a / scale, b / scale, c0 / scale, 1e-13);
    std::optional<Param> start;
    for (int k = 0; k < roots.count; ++k) {
      const double r = roots.root[k];
      if (r > centre[0] && (!start || r < (*start)[0])) start = Param{r, s};
    }
    if (!start || !inDomain(cell.type, *start) || !project(p, *start)) continue;
    std::vector<CellCrossing> none;
    int unused = -1;
    const std::optional<std::vector<Param>> path = follow(p, cell.type, *start, none, &unused);
    if (!path) continue;  // reached the boundary: an open curve
    std::vector<Param> loop = {*start};
    loop.insert(loop.end(), path->begin(), path->end());
    Segment segment;
    segment.surfaceId = cell.surfaceId;
    segment.closed = true;
    for (std::size_t k = 0; k + 1 < loop.size(); ++k)
      segment.points.push_back(positionOf(p, loop[k]));
    segment.points.push_back(segment.points.front());
    segments_.push_back(std::move(segment));
    loops.push_back(std::move(loop));
  }
}

// The pieces joined at the crossings they share: open chains first (from a
// crossing with one piece), then the closed ones.
std::vector<Isoline> LevelTracer::join() const {
  std::vector<std::array<int, 2>> at(crossings_.size(), {-1, -1});  // pieces at each crossing
  for (std::size_t k = 0; k < segments_.size(); ++k)
    for (int end : {segments_[k].start, segments_[k].end}) {
      if (end < 0) continue;
      std::array<int, 2>& slot = at[static_cast<std::size_t>(end)];
      if (slot[0] < 0)
        slot[0] = static_cast<int>(k);
      else if (slot[1] < 0)
        slot[1] = static_cast<int>(k);  // a third (never expected) stays unjoined
    }
  const auto other = [&](int crossing, int piece) {
    const std::array<int, 2>& slot = at[static_cast<std::size_t>(crossing)];
    return slot[0] == piece ? slot[1] : slot[0];
  };
  std::vector<char> used(segments_.size(), 0);
  std::vector<Isoline> out;
  // Follows pieces from `first`, entered at crossing `from`.
  const auto chain = [&](int first, int from) {
    Isoline line;
    line.level = level_;
    line.surfaceId = segments_[static_cast<std::size_t>(first)].surfaceId;
    int piece = first, crossing = from;
    while (piece >= 0 && !used[static_cast<std::size_t>(piece)]) {
      used[static_cast<std::size_t>(piece)] = 1;
      const Segment& s = segments_[static_cast<std::size_t>(piece)];
      const bool forward = s.start == crossing;
      const std::size_t skip = line.points.empty() ? 0 : 1;  // the shared crossing once
      if (forward)
        line.points.insert(line.points.end(), s.points.begin() + static_cast<std::ptrdiff_t>(skip),
                           s.points.end());
      else
        line.points.insert(line.points.end(), s.points.rbegin() + static_cast<std::ptrdiff_t>(skip),
                           s.points.rend());
      crossing = forward ? s.end : s.start;
      piece = other(crossing, piece);
    }
    line.closed = crossing == from && piece == first;
    return line;
  };
  for (std::size_t k = 0; k < segments_.size(); ++k) {
    const Segment& s = segments_[k];
    if (s.closed) {
      used[k] = 1;
      out.push_back({level_, s.surfaceId, s.points, true});
      continue;
    }
    const int piece = static_cast<int>(k);
    if (used[k]) continue;  // taken by a chain from its other end
    if (other(s.start, piece) < 0)
      out.push_back(chain(piece, s.start));
    else if (other(s.end, piece) < 0)
      out.push_back(chain(piece, s.end));
  }
  for (std::size_t k = 0; k < segments_.size(); ++k)
    if (!used[k]) out.push_back(chain(static_cast<int>(k), segments_[k].start));
  return out;
}

}  // namespace

int nodeCount(IsolineCellType type) {
  switch (type) {
    case IsolineCellType::kBilinearQuad:
      return 4;
    case IsolineCellType::kBiquadraticQuad:
      return 9;
    case IsolineCellType::kLinearTriangle:
      return 3;
    case IsolineCellType::kQuadraticTriangle:
      return 6;
  }
  return 0;
}

std::vector<Isoline> traceIsolines(std::span<const Vec3d> points, std::span<const double> values,
                                   std::span<const IsolineCell> cells,
                                   std::span<const double> levels, double chordTolerance,
                                   IsolineStats* stats) {
  ISOLUX_CHECK(points.size() == values.size());
  std::vector<CellPolynomials> polynomials(cells.size());
  parallelFor(std::size_t{0}, cells.size(), [&](std::size_t c) {
    for (int k = 0; k < nodeCount(cells[c].type); ++k)
      ISOLUX_CHECK(cells[c].nodes[static_cast<std::size_t>(k)] >= 0 &&
                   static_cast<std::size_t>(cells[c].nodes[static_cast<std::size_t>(k)]) <
                       points.size());
    polynomials[c] = polynomialsOf(cells[c], points, values);
  });
  std::vector<std::vector<Isoline>> perLevel(levels.size());
  std::vector<IsolineStats> perLevelStats(levels.size());
  parallelFor(std::size_t{0}, levels.size(), [&](std::size_t k) {
    // A node exactly on the level would put a crossing on a corner shared
    // by several cells: nudge the level past it by a few ulps instead.
    double level = levels[k];
    while (std::find(values.begin(), values.end(), level) != values.end())
      level = std::nextafter(level, std::numeric_limits<double>::infinity());
    LevelTracer tracer(points, values, cells, polynomials, level, chordTolerance);
    perLevel[k] = tracer.trace(perLevelStats[k]);
    for (Isoline& line : perLevel[k])
      line.level = levels[k];
  });
  std::vector<Isoline> out;
  for (std::size_t k = 0; k < levels.size(); ++k) {
    if (stats) {
      stats->segments += perLevelStats[k].segments;
      stats->failures += perLevelStats[k].failures;
    }
    for (Isoline& line : perLevel[k])
      out.push_back(std::move(line));
  }
  return out;
}

std::vector<double> roundLevels(double low, double high) {
  low = std::max(low, 0.0);
  if (!(high > low) || !std::isfinite(high)) return {};
  const double range = high - low;
  // Steps m x 10^e from the 1-2-2.5-5 series; the count of multiples
  // strictly inside (low, high) nearest to 11, in ratio.
  double bestStep = 0, bestScore = std::numeric_limits<double>::infinity();
  const double exponent = std::floor(std::log10(range / 11));
  for (double e = exponent - 1; e <= exponent + 1; ++e)
    for (double m : {1.0, 2.0, 2.5, 5.0}) {
      const double step = m * std::pow(10.0, e);
      const double first = std::floor(low / step) + 1, last = std::ceil(high / step) - 1;
      const double count = last - first + 1;
      if (count < 1) continue;
      const double score = std::abs(std::log(count / 11));
      if (score < bestScore) {
        bestScore = score;
        bestStep = step;
      }
    }
  std::vector<double> out;
  if (bestStep == 0) return out;
  for (double k = std::floor(low / bestStep) + 1; k * bestStep < high; ++k)
    if (k * bestStep > low) out.push_back(k * bestStep);
  return out;
}

}  // namespace isolux
