// Cell meshes refined for an added field (solver/refined_mesh.h).
#include "solver/refined_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "core/error.h"

namespace isolux {

namespace {

// The interval of `knots` that holds x (as FaceReconstruction::locate).
std::size_t intervalOf(const std::vector<double>& knots, double x) {
  const auto it = std::upper_bound(knots.begin() + 1, knots.end() - 1, x);
  return static_cast<std::size_t>(it - knots.begin()) - 1;
}

// Lagrange weights on n = 2 (0, 1) or n = 3 (0, 1/2, 1) nodes at x.
void shape(int n, double x, double (&w)[3]) {
  if (n == 2) {
    w[0] = 1 - x, w[1] = x, w[2] = 0;
  } else {
    w[0] = 2 * (x - 0.5) * (x - 1), w[1] = 4 * x * (1 - x), w[2] = 2 * x * (x - 0.5);
  }
}

}  // namespace

RefinedGrid refineGrid(const FaceReconstruction& field, const AddedField& added,
                       const AddedTolerance& tolerance, double minEdge) {
  const FaceFrame& frame = field.frame();
  // Check points at most 1/32 of the longer side apart, at least 3 per axis.
  const double spacing = std::max(frame.width, frame.height) / 32;
  RefinedGrid grid{field.knotsU(), field.knotsV()};
  for (int round = 0; round < 64; ++round) {
    const std::size_t ns = grid.s.size() - 1, nt = grid.t.size() - 1;
    std::vector<char> cutS(ns, 0), cutT(nt, 0);
    for (std::size_t j = 0; j < nt; ++j) {
      for (std::size_t i = 0; i < ns; ++i) {
        const double s0 = grid.s[i], s1 = grid.s[i + 1], t0 = grid.t[j], t1 = grid.t[j + 1];
        const double w = (s1 - s0) * frame.width, h = (t1 - t0) * frame.height;
        const bool canS = w > minEdge && w >= 0.5 * h, canT = h > minEdge && h >= 0.5 * w;
        if (!canS && !canT) continue;
        auto g = [&](double a, double b) {
          return added(frame.point(s0 + a * (s1 - s0), t0 + b * (t1 - t0)));
        };
        // The cell is written with its parent's nodes: 4 (bilinear) or 9.
        const FaceCell& parent =
            field
                .cells()[intervalOf(field.knotsV(), 0.5 * (t0 + t1)) * (field.knotsU().size() - 1) +
                         intervalOf(field.knotsU(), 0.5 * (s0 + s1))];
        const bool nine = parent.degreeU == 2 || parent.degreeV == 2;
        const int n = nine ? 3 : 2;
        double node[3][3];
        for (int a = 0; a < n; ++a)
          for (int b = 0; b < n; ++b)
            node[a][b] = g(a / (n - 1.0), b / (n - 1.0));
        bool misses = false;
        const int na = std::max(3, static_cast<int>(std::ceil(w / spacing)));
        const int nb = std::max(3, static_cast<int>(std::ceil(h / spacing)));
        for (int ka = 1; ka <= na && !misses; ++ka)
          for (int kb = 1; kb <= nb && !misses; ++kb) {
            const double a = ka / (na + 1.0), b = kb / (nb + 1.0);
            double wa[3], wb[3];
            shape(n, a, wa);
            shape(n, b, wb);
            double interpolant = 0;
            for (int p = 0; p < n; ++p)
              for (int q = 0; q < n; ++q)
                interpolant += wa[p] * wb[q] * node[p][q];
            const double ga = g(a, b);
            misses = tolerance.missed(std::abs(ga - interpolant), ga, [&] {
              return field(s0 + a * (s1 - s0), t0 + b * (t1 - t0));
            });
          }
        if (!misses) continue;
        if (canS) cutS[i] = 1;
        if (canT) cutT[j] = 1;
      }
    }
    auto apply = [](std::vector<double>& knots, const std::vector<char>& cut) {
      std::vector<double> out = {knots.front()};
      bool any = false;
      for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
        if (cut[i]) out.push_back(0.5 * (knots[i] + knots[i + 1])), any = true;
        out.push_back(knots[i + 1]);
      }
      knots = std::move(out);
      return any;
    };
    const bool changedS = apply(grid.s, cutS);
    const bool changedT = apply(grid.t, cutT);
    if (!changedS && !changedT) break;
  }
  return grid;
}

FaceMesh faceMesh(const FaceReconstruction& field, std::span<const Vec3d> polygon,
                  const RefinedGrid& grid) {
  const FaceFrame& frame = field.frame();
  // Values come from the written cells' own interpolants (not from
  // field(s, t), which need not return a node's value where knots crowd at
  // an edge): exact at the old nodes, the same function in between.
  const FaceMesh plain = faceMesh(field, polygon);
  const std::size_t cellsU = field.knotsU().size() - 1;
  std::vector<std::size_t> parentOf(plain.cells.size());
  for (std::size_t k = 0; k < field.cells().size(); ++k)
    parentOf[static_cast<std::size_t>(field.cells()[k].j) * cellsU +
             static_cast<std::size_t>(field.cells()[k].i)] = k;
  auto valueIn = [&](const FaceMeshCell& c, double s, double t) {
    const double s0 = plain.s[c.nodes[0]], s1 = plain.s[c.nodes[2]];
    const double t0 = plain.t[c.nodes[0]], t1 = plain.t[c.nodes[2]];
    const double x = s1 > s0 ? (s - s0) / (s1 - s0) : 0, y = t1 > t0 ? (t - t0) / (t1 - t0) : 0;
    const int n = c.nodeCount == 4 ? 2 : 3;
    double wx[3], wy[3];
    shape(n, x, wx);
    shape(n, y, wy);
    constexpr int kAt[9][2] = {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 0},
                               {2, 1}, {1, 2}, {0, 1}, {1, 1}};
    double v = 0;
    for (int k = 0; k < c.nodeCount; ++k) {
      const int a = n == 2 ? kAt[k][0] / 2 : kAt[k][0], b = n == 2 ? kAt[k][1] / 2 : kAt[k][1];
      v += wx[a] * wy[b] * plain.irradiance[static_cast<std::size_t>(c.nodes[k])];
    }
    return v;
  };

  const std::size_t ns = grid.s.size() - 1, nt = grid.t.size() - 1;
  // Nodes on the doubled grid (knots at even indices, midpoints at odd ones),
  // made on first use.
  FaceMesh mesh;
  const std::size_t stride = 2 * ns + 1;
  std::vector<int> index(stride * (2 * nt + 1), -1);
  auto coordinate = [](const std::vector<double>& knots, std::size_t a) {
    return a % 2 == 0 ? knots[a / 2] : 0.5 * (knots[a / 2] + knots[a / 2 + 1]);
  };
  auto nodeAt = [&](std::size_t a, std::size_t b, const FaceMeshCell& parent) {
    int& k = index[b * stride + a];
    if (k >= 0) return k;
    const double s = coordinate(grid.s, a), t = coordinate(grid.t, b);
    k = static_cast<int>(mesh.positions.size());
    mesh.positions.push_back(frame.point(s, t));
    mesh.s.push_back(s);
    mesh.t.push_back(t);
    mesh.irradiance.push_back(valueIn(parent, s, t));
    return k;
  };
  constexpr int kOffsets[9][2] = {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 0},
                                  {2, 1}, {1, 2}, {0, 1}, {1, 1}};
  mesh.cells.reserve(ns * nt);
  for (std::size_t j = 0; j < nt; ++j) {
    const std::size_t pj = intervalOf(field.knotsV(), 0.5 * (grid.t[j] + grid.t[j + 1]));
    for (std::size_t i = 0; i < ns; ++i) {
      const std::size_t pi = intervalOf(field.knotsU(), 0.5 * (grid.s[i] + grid.s[i + 1]));
      const FaceMeshCell& parent = plain.cells[parentOf[pj * cellsU + pi]];
      FaceMeshCell m;
      m.degreeU = parent.degreeU;
      m.degreeV = parent.degreeV;
      m.bound = parent.bound;
      m.nodeCount = parent.nodeCount;
      for (int k = 0; k < m.nodeCount; ++k)
        m.nodes[k] = nodeAt(2 * i + kOffsets[k][0], 2 * j + kOffsets[k][1], parent);
      m.inside = insidePolygon(frame, polygon, coordinate(grid.s, 2 * i + 1),
                               coordinate(grid.t, 2 * j + 1));
      mesh.cells.push_back(m);
    }
  }
  return mesh;
}

TriangleMesh refineTriangles(const TriangleMesh& in, const AddedField& added,
                             const AddedTolerance& tolerance, double minEdge) {
  TriangleMesh out = in;
  out.cells.clear();
  using Bary = std::array<double, 3>;
  // A triangle being cut: its corner nodes and their barycentric coordinates
  // in its original cell.
  struct Piece {
    std::array<int, 3> corner;
    std::array<Bary, 3> at;
  };
  std::map<std::pair<int, int>, int> middle;  // an edge's (lower node first) midpoint node
  for (const TriangleMeshCell& c : in.cells)
    if (c.nodeCount == 6)
      for (int e = 0; e < 3; ++e) {
        const int a = c.nodes[e], b = c.nodes[(e + 1) % 3];
        middle.emplace(std::minmax(a, b), c.nodes[3 + e]);
      }
  for (const TriangleMeshCell& cell : in.cells) {
    // The parent's value of node array `v` at barycentric l.
    auto shape = [&](const std::vector<double>& v, const Bary& l) {
      const auto n = [&](int k) { return v[static_cast<std::size_t>(cell.nodes[k])]; };
      if (cell.nodeCount == 3) return l[0] * n(0) + l[1] * n(1) + l[2] * n(2);
      return l[0] * (2 * l[0] - 1) * n(0) + l[1] * (2 * l[1] - 1) * n(1) +
             l[2] * (2 * l[2] - 1) * n(2) + 4 * l[0] * l[1] * n(3) + 4 * l[1] * l[2] * n(4) +
             4 * l[2] * l[0] * n(5);
    };
    auto position = [&](const Bary& l) {
      return l[0] * in.positions[static_cast<std::size_t>(cell.nodes[0])] +
             l[1] * in.positions[static_cast<std::size_t>(cell.nodes[1])] +
             l[2] * in.positions[static_cast<std::size_t>(cell.nodes[2])];
    };
    // The midpoint node of edge (a, b) at barycentric l, shared by edge.
    auto midpoint = [&](int a, int b, const Bary& l) {
      const auto [it, isNew] = middle.emplace(std::minmax(a, b), 0);
      if (!isNew) return it->second;
      it->second = static_cast<int>(out.positions.size());
      out.positions.push_back(position(l));
      out.irradiance.push_back(shape(in.irradiance, l));
      for (int c = 0; c < 3; ++c)
        out.channels[c].push_back(shape(in.channels[c], l));
      return it->second;
    };
    auto mean = [](const Bary& p, const Bary& q) {
      return Bary{0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2])};
    };
    auto emit = [&](const Piece& p) {
      TriangleMeshCell c = cell;
      c.nodes = {p.corner[0], p.corner[1], p.corner[2], 0, 0, 0};
      if (cell.nodeCount == 6)
        for (int e = 0; e < 3; ++e)
          c.nodes[3 + e] =
              midpoint(p.corner[e], p.corner[(e + 1) % 3], mean(p.at[e], p.at[(e + 1) % 3]));
      out.cells.push_back(c);
    };
    std::vector<Piece> work = {{{cell.nodes[0], cell.nodes[1], cell.nodes[2]},
                                {Bary{1, 0, 0}, Bary{0, 1, 0}, Bary{0, 0, 1}}}};
    while (!work.empty()) {
      const Piece p = work.back();
      work.pop_back();
      const Vec3d a = position(p.at[0]), b = position(p.at[1]), c = position(p.at[2]);
      const double longest = std::max({length(b - a), length(c - b), length(a - c)});
      bool cut = longest > minEdge;
      if (cut) {
        // Corners a hair inside: the added field may jump across the
        // doubled nodes of a face's boundary.
        const Vec3d centre = (a + b + c) / 3.0;
        auto inside = [&](const Vec3d& q) { return added(q + 1e-6 * (centre - q)); };
        const double ga = inside(a), gb = inside(b), gc = inside(c);
        // Whether g at piece coordinates w misses `interpolant` there.
        auto misses = [&](const Bary& w, double g, double interpolant) {
          Bary l{};  // w in the original cell's coordinates
          for (int k = 0; k < 3; ++k)
            l[k] = w[0] * p.at[0][k] + w[1] * p.at[1][k] + w[2] * p.at[2][k];
          return tolerance.missed(std::abs(g - interpolant), g,
                                  [&] { return shape(in.irradiance, l); });
        };
        if (cell.nodeCount == 3) {
          cut = misses({0.5, 0.5, 0}, inside(0.5 * (a + b)), 0.5 * (ga + gb)) ||
                misses({0, 0.5, 0.5}, inside(0.5 * (b + c)), 0.5 * (gb + gc)) ||
                misses({0.5, 0, 0.5}, inside(0.5 * (c + a)), 0.5 * (gc + ga)) ||
                misses({1.0 / 3, 1.0 / 3, 1.0 / 3}, added(centre), (ga + gb + gc) / 3);
        } else {
          // Quadratic: g at the corners and edge midpoints, checked at the
          // centroid and at the midpoints of the four sub-triangles' inner
          // edges, (1/2, 1/4, 1/4) and its turns.
          const double mab = inside(0.5 * (a + b)), mbc = inside(0.5 * (b + c)),
                       mca = inside(0.5 * (c + a));
          auto quadratic = [&](double l0, double l1, double l2) {
            return l0 * (2 * l0 - 1) * ga + l1 * (2 * l1 - 1) * gb + l2 * (2 * l2 - 1) * gc +
                   4 * (l0 * l1 * mab + l1 * l2 * mbc + l2 * l0 * mca);
          };
          cut = misses({1.0 / 3, 1.0 / 3, 1.0 / 3}, added(centre),
                       quadratic(1.0 / 3, 1.0 / 3, 1.0 / 3));
          const Bary l[3] = {{0.5, 0.25, 0.25}, {0.25, 0.5, 0.25}, {0.25, 0.25, 0.5}};
          for (const Bary& w : l)
            cut = cut ||
                  misses(w, added(w[0] * a + w[1] * b + w[2] * c), quadratic(w[0], w[1], w[2]));
        }
      }
      if (!cut) {
        emit(p);
        continue;
      }
      const std::array<Bary, 3> m = {mean(p.at[0], p.at[1]), mean(p.at[1], p.at[2]),
                                     mean(p.at[2], p.at[0])};
      const int m01 = midpoint(p.corner[0], p.corner[1], m[0]);
      const int m12 = midpoint(p.corner[1], p.corner[2], m[1]);
      const int m20 = midpoint(p.corner[2], p.corner[0], m[2]);
      work.push_back({{p.corner[0], m01, m20}, {p.at[0], m[0], m[2]}});
      work.push_back({{m01, p.corner[1], m12}, {m[0], p.at[1], m[1]}});
      work.push_back({{m20, m12, p.corner[2]}, {m[2], m[1], p.at[2]}});
      work.push_back({{m01, m12, m20}, {m[0], m[1], m[2]}});
    }
  }
  return out;
}

std::vector<Vec3d> pointsInsideCells(const TriangleMesh& mesh) {
  std::vector<Vec3d> out = mesh.positions;
  std::vector<char> done(mesh.positions.size(), 0);
  for (const TriangleMeshCell& c : mesh.cells) {
    const Vec3d centre = (mesh.positions[static_cast<std::size_t>(c.nodes[0])] +
                          mesh.positions[static_cast<std::size_t>(c.nodes[1])] +
                          mesh.positions[static_cast<std::size_t>(c.nodes[2])]) /
                         3.0;
    for (int k = 0; k < c.nodeCount; ++k) {
      const auto n = static_cast<std::size_t>(c.nodes[static_cast<std::size_t>(k)]);
      if (done[n]) continue;
      done[n] = 1;
      out[n] = out[n] + 1e-6 * (centre - out[n]);
    }
  }
  return out;
}

}  // namespace isolux
