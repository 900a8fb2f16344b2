// Isolux lines on single cells with known interpolants (solver/isolines.h):
// every vertex on the level, the ends at the exact roots on the edges, the
// chord within its tolerance, saddles connected as the asymptotic decider
// says, closed curves inside a cell, and pieces joined across a shared edge
// only where the neighbours agree on it.
#include "solver/isolines.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

namespace isolux {
namespace {

using Field = std::function<double(double, double)>;

// A rectangle cell: parametric (r, s) to 3D, a 2 x 0.5 m rectangle in a
// tilted plane, so that the parametric and metric coordinates differ.
const Vec3d kOrigin{1, -2, 0.5}, kU{2, 0, 0}, kV{0, 0.3, 0.4};

Vec3d at(double r, double s) {
  return kOrigin + r * kU + s * kV;
}
std::array<double, 2> paramOf(const Vec3d& x) {
  const Vec3d d = x - kOrigin;
  return {dot(d, kU) / dot(kU, kU), dot(d, kV) / dot(kV, kV)};
}

// The lattice point (r, s) of each node of a quad in VTK's order.
constexpr double kQuadNodes[9][2] = {{0, 0},   {1, 0},   {1, 1},   {0, 1},    {0.5, 0},
                                     {1, 0.5}, {0.5, 1}, {0, 0.5}, {0.5, 0.5}};

struct Mesh {
  std::vector<Vec3d> points;
  std::vector<double> values;
  std::vector<IsolineCell> cells;
};

// One quad cell over r in [r0, r0 + 1] of the field f(r, s) (r0 shifts the
// cell along kU; its nodes are new unless `shared` maps (r, s) to one).
Mesh quadCell(IsolineCellType type, const Field& f) {
  Mesh m;
  IsolineCell cell;
  cell.type = type;
  for (int k = 0; k < nodeCount(type); ++k) {
    m.points.push_back(at(kQuadNodes[k][0], kQuadNodes[k][1]));
    m.values.push_back(f(kQuadNodes[k][0], kQuadNodes[k][1]));
    cell.nodes[static_cast<std::size_t>(k)] = k;
  }
  m.cells.push_back(cell);
  return m;
}

std::vector<Isoline> trace(const Mesh& m, double level, IsolineStats* stats = nullptr) {
  const double levels[] = {level};
  IsolineStats own;
  std::vector<Isoline> lines =
      traceIsolines(m.points, m.values, m.cells, levels, 1e-3, stats ? stats : &own);
  EXPECT_EQ((stats ? stats : &own)->failures, 0);
  return lines;
}

// Every vertex on the level of f; every chord's midpoint within the chord
// tolerance (1e-3 of the cell) of the curve, measured by |f - level| / |grad f|
// in parametric units.
void expectOnLevel(const std::vector<Isoline>& lines, const Field& f, double level) {
  for (const Isoline& line : lines) {
    EXPECT_EQ(line.level, level);
    ASSERT_GE(line.points.size(), 2u);
    for (const Vec3d& x : line.points) {
      const auto [r, s] = paramOf(x);
      EXPECT_LT(std::abs(f(r, s) - level), 1e-9 * std::abs(level)) << r << " " << s;
    }
    for (std::size_t k = 0; k + 1 < line.points.size(); ++k) {
      const auto [r, s] = paramOf(0.5 * (line.points[k] + line.points[k + 1]));
      const double h = 1e-7;
      const double gr = (f(r + h, s) - f(r - h, s)) / (2 * h),
                   gs = (f(r, s + h) - f(r, s - h)) / (2 * h);
      EXPECT_LT(std::abs(f(r, s) - level) / std::hypot(gr, gs), 1.5e-3);
    }
  }
}

// The lines' end points in parametric coordinates, sorted.
std::vector<std::array<double, 2>> endsOf(const Isoline& line) {
  std::vector<std::array<double, 2>> ends = {paramOf(line.points.front()),
                                             paramOf(line.points.back())};
  std::sort(ends.begin(), ends.end());
  return ends;
}

void expectEnds(const Isoline& line, std::array<double, 2> a, std::array<double, 2> b) {
  auto ends = endsOf(line);
  std::vector<std::array<double, 2>> want = {a, b};
  std::sort(want.begin(), want.end());
  for (int k = 0; k < 2; ++k)
    for (int c = 0; c < 2; ++c)
      EXPECT_NEAR(ends[static_cast<std::size_t>(k)][static_cast<std::size_t>(c)],
                  want[static_cast<std::size_t>(k)][static_cast<std::size_t>(c)], 1e-12);
}

TEST(Isolines, BilinearCellFollowsItsHyperbolaToTheExactEdgeRoots) {
  const Field f = [](double r, double s) { return 1 + 2 * r + 3 * s + 4 * r * s; };
  const Mesh m = quadCell(IsolineCellType::kBilinearQuad, f);
  // Level 5: 3 + 7 s = 5 on r = 1, 4 + 6 r = 5 on s = 1.
  const std::vector<Isoline> lines = trace(m, 5);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_FALSE(lines[0].closed);
  expectEnds(lines[0], {1, 2.0 / 7}, {1.0 / 6, 1});
  expectOnLevel(lines, f, 5);
  // A curved piece: more than its chord.
  EXPECT_GT(lines[0].points.size(), 3u);
}

TEST(Isolines, BiquadraticCellCrossesEachEdgeTwiceAndClosesInside) {
  const Field f = [](double r, double s) {
    return 1 + (r - 0.5) * (r - 0.5) + 2 * (s - 0.45) * (s - 0.45);
  };
  const Mesh m = quadCell(IsolineCellType::kBiquadraticQuad, f);
  // Inside the cell: an ellipse round the minimum, one closed line.
  std::vector<Isoline> lines = trace(m, 1.05);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_TRUE(lines[0].closed);
  EXPECT_EQ(lines[0].points.front(), lines[0].points.back());
  EXPECT_GT(lines[0].points.size(), 20u);
  expectOnLevel(lines, f, 1.05);
  // Level 1.45 crosses the edges r = 0 and r = 1 twice, s = 0 twice, s = 1
  // not: on s = 0, (r - 1/2)^2 = 0.045 - 0 (r = 1/2 -+ sqrt(0.045)); on r = 0
  // and r = 1, 2 (s - 0.45)^2 = 0.2 (s = 0.45 -+ sqrt(0.1)); on s = 1,
  // (r - 1/2)^2 = 0.45 - 0.605 < 0. Three arcs: two round the lower corners,
  // one across the top.
  lines = trace(m, 1.45);
  ASSERT_EQ(lines.size(), 3u);
  expectOnLevel(lines, f, 1.45);
  const double dr = std::sqrt(0.045), ds = std::sqrt(0.1);
  std::sort(lines.begin(), lines.end(),
            [](const Isoline& a, const Isoline& b) { return endsOf(a) < endsOf(b); });
  expectEnds(lines[0], {0, 0.45 - ds}, {0.5 - dr, 0});
  expectEnds(lines[1], {0, 0.45 + ds}, {1, 0.45 + ds});
  expectEnds(lines[2], {0.5 + dr, 0}, {1, 0.45 - ds});
  for (const Isoline& line : lines)
    EXPECT_FALSE(line.closed);
}

// Corners 11, 9, 11, 9: a saddle of value 10 at the centre. Above it the
// lines cut off the corners of 11, below it those of 9 (the asymptotic
// decider), however close to the saddle's value.
TEST(Isolines, BilinearSaddleConnectsAsTheAsymptoticDecider) {
  const Field f = [](double r, double s) { return 10 + 4 * (r - 0.5) * (s - 0.5); };
  const Mesh m = quadCell(IsolineCellType::kBilinearQuad, f);
  for (double offset : {0.2, 1e-3, 1e-6}) {
    // (r - 1/2)(s - 1/2) = offset / 4: on the edges, 1/2 -+ offset / 2.
    const double d = offset / 2;
    std::vector<Isoline> above = trace(m, 10 + offset);
    ASSERT_EQ(above.size(), 2u) << offset;
    expectOnLevel(above, f, 10 + offset);
    const int first = paramOf(above[0].points.front())[0] < 0.5 ? 0 : 1;
    expectEnds(above[static_cast<std::size_t>(first)], {0.5 - d, 0}, {0, 0.5 - d});
    expectEnds(above[static_cast<std::size_t>(1 - first)], {0.5 + d, 1}, {1, 0.5 + d});
    std::vector<Isoline> below = trace(m, 10 - offset);
    ASSERT_EQ(below.size(), 2u) << offset;
    expectOnLevel(below, f, 10 - offset);
    const int low = paramOf(below[0].points.front())[1] < 0.5 ? 0 : 1;
    expectEnds(below[static_cast<std::size_t>(low)], {0.5 + d, 0}, {1, 0.5 - d});
    expectEnds(below[static_cast<std::size_t>(1 - low)], {0.5 - d, 1}, {0, 0.5 + d});
  }
}

// Two biquadratic cells side by side sharing their edge's three nodes: a
// curve round a minimum on that edge is one closed line of both.
TEST(Isolines, PiecesJoinAcrossASharedEdge) {
  const Field f = [](double r, double s) { return 3 + (r - 1) * (r - 1) + (s - 0.5) * (s - 0.5); };
  Mesh m;
  // Nodes on a 5 x 3 lattice over r in [0, 2], s in [0, 1].
  const auto node = [](int i, int j) { return static_cast<long long>(j * 5 + i); };
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 5; ++i) {
      m.points.push_back(at(i * 0.5, j * 0.5));
      m.values.push_back(f(i * 0.5, j * 0.5));
    }
  for (int c = 0; c < 2; ++c) {
    IsolineCell cell;
    cell.type = IsolineCellType::kBiquadraticQuad;
    for (int k = 0; k < 9; ++k)
      cell.nodes[static_cast<std::size_t>(k)] = node(2 * c + static_cast<int>(2 * kQuadNodes[k][0]),
                                                     static_cast<int>(2 * kQuadNodes[k][1]));
    m.cells.push_back(cell);
  }
  IsolineStats stats;
  const std::vector<Isoline> lines = trace(m, 3.1, &stats);
  EXPECT_EQ(stats.segments, 2);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_TRUE(lines[0].closed);
  EXPECT_EQ(lines[0].points.front(), lines[0].points.back());
  // On the level: here paramOf's r runs over [0, 2].
  for (const Vec3d& x : lines[0].points) {
    const auto [r, s] = paramOf(x);
    EXPECT_LT(std::abs(f(r, s) - 3.1), 1e-9 * 3.1);
  }
}

// A linear triangle beside a quadratic one across the diagonal of a square:
// joined into one line where the quadratic's midpoint on the diagonal is the
// mean of its ends (the field is continuous, to rounding), two lines where
// it is not (the field jumps across the diagonal; no continuity is faked).
TEST(Isolines, PiecesJoinOnlyWhereNeighboursAgreeOnTheEdge) {
  Mesh m;
  // Square (0,0) (1,0) (1,1) (0,1), split along its diagonal 1-3; points
  // 4, 5, 6 the midpoints of the diagonal, of r = 1 and of s = 1.
  m.points = {at(0, 0), at(1, 0), at(1, 1), at(0, 1), at(0.5, 0.5), at(1, 0.5), at(0.5, 1)};
  m.values = {0, 1, 4, 3, 2, 2.5, 3.5};  // linear on each edge of the quadratic
  IsolineCell linear, quadratic;
  linear.type = IsolineCellType::kLinearTriangle;
  linear.nodes = {0, 1, 3};
  quadratic.type = IsolineCellType::kQuadraticTriangle;
  quadratic.nodes = {1, 2, 3, 5, 6, 4};
  m.cells = {linear, quadratic};
  // Level 2: from r = 0 (s = 2/3) through the diagonal's middle to r = 1
  // (s = 1/3).
  std::vector<Isoline> lines = trace(m, 2);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_FALSE(lines[0].closed);
  expectEnds(lines[0], {0, 2.0 / 3}, {1, 1.0 / 3});
  EXPECT_EQ(lines[0].points.size(), 3u);  // straight in both: the chords
  // The quadratic's middle node a rounding away from the linear
  // triangle's mean of its corners, in place and value (as a field file
  // writes a biquadratic cell's node beside a linear cell): still one.
  Mesh nudged = m;
  nudged.points[4].x = std::nextafter(nudged.points[4].x, 10.0);
  nudged.values[4] = std::nextafter(2.0, 3.0);
  EXPECT_EQ(trace(nudged, 2).size(), 1u);
  m.values[4] = 2.2;
  lines = trace(m, 2);
  EXPECT_EQ(lines.size(), 2u);
}

TEST(Isolines, RoundLevelsAreMultiplesOfARoundStep) {
  EXPECT_EQ(roundLevels(0, 700),
            (std::vector<double>{50, 100, 150, 200, 250, 300, 350, 400, 450, 500, 550, 600, 650}));
  for (const auto& [low, high] : std::vector<std::pair<double, double>>{
           {0, 1}, {3, 7}, {12.5, 963}, {0.0021, 0.0078}, {-5, 48}, {100, 101}, {0, 1234567}}) {
    const std::vector<double> levels = roundLevels(low, high);
    ASSERT_GE(levels.size(), 7u) << low << " " << high;
    EXPECT_LE(levels.size(), 16u) << low << " " << high;
    const double step = levels[1] - levels[0];
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
                std::abs(mantissa - 2.5) < 1e-9 || std::abs(mantissa - 5) < 1e-9)
        << step;
    for (std::size_t k = 0; k < levels.size(); ++k) {
      EXPECT_GT(levels[k], std::max(low, 0.0));
      EXPECT_LT(levels[k], high);
      EXPECT_NEAR(levels[k] / step, std::round(levels[k] / step), 1e-9);
    }
  }
  EXPECT_TRUE(roundLevels(0, 0).empty());
  EXPECT_TRUE(roundLevels(-3, -1).empty());
}

}  // namespace
}  // namespace isolux
