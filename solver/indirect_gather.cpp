#include "solver/indirect_gather.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>
#include <mutex>
#include <numbers>
#include <utility>

#include "core/cancellation.h"
#include "core/error.h"
#include "core/parallel.h"
#include "core/polygon.h"
#include "sampling/irradiance.h"
#include "solver/ray_visibility.h"

namespace isolux {

namespace {

// Quadrant i of triangle t's midpoint subdivision, oriented as t.
SubPatch quadrant(const SubPatch& t, std::uint64_t i) {
  const Vec3d ab = 0.5 * (t[0] + t[1]), bc = 0.5 * (t[1] + t[2]), ca = 0.5 * (t[2] + t[0]);
  switch (i) {
    case 0:
      return {t[0], ab, ca};
    case 1:
      return {ab, t[1], bc};
    case 2:
      return {ca, bc, t[2]};
    default:
      return {ab, bc, ca};
  }
}

// A sub-triangle of a piece: the piece's index (element x steps^2 + piece),
// how many halvings, and the quadrant taken at each (2 bits, the first
// lowest).
constexpr int kLevelBits = 4, kPathBits = 24;
std::uint64_t subKey(std::uint64_t piece, std::uint64_t level, std::uint64_t path) {
  return piece << (kLevelBits + kPathBits) | level << kPathBits | path;
}
std::uint64_t levelOf(std::uint64_t key) {
  return (key >> kPathBits) & ((1u << kLevelBits) - 1);
}
SubPatch subTriangle(SubPatch t, std::uint64_t key) {
  for (std::uint64_t l = 0; l < levelOf(key); ++l)
    t = quadrant(t, (key >> (2 * l)) & 3u);
  return t;
}
// The middle quadrant has its parent's centroid: the key of the coarsest
// sub-triangle with the same centroid, so that each centroid is asked once.
std::uint64_t centroidKey(std::uint64_t key) {
  while (levelOf(key) > 0) {
    const std::uint64_t last = 2 * (levelOf(key) - 1);
    if (((key >> last) & 3u) != 3u) break;
    key = (key & ~(std::uint64_t(3) << last)) - (std::uint64_t(1) << kPathBits);
  }
  return key;
}

// How far two halves' visible fractions may differ for their node to be
// taken whole (GatherClusters).
constexpr double kVisibilityAgreement = 0.1;
// A node of fewer elements costs as many factors taken whole (its two
// halves' representatives) as one by one.
constexpr std::uint32_t kSmallestCluster = 4;

}  // namespace

IndirectGather::IndirectGather(const ElementMesh& mesh, std::span<const Rgb> reflected,
                               const ElementVisibility& visibility, GatherChildren children,
                               GatherClusters clusters)
    : mesh_(mesh),
      reflected_(reflected),
      visibility_(visibility),
      children_(std::move(children)),
      clusters_(clusters) {
  ISOLUX_CHECK_EQ(reflected.size(), mesh.elements.size());
  const std::size_t n = mesh.elements.size();
  if (children_.steps > 0) {
    const auto per = static_cast<std::size_t>(children_.steps * children_.steps);
    ISOLUX_CHECK_EQ(children_.reflected.size(), per * n);
    means_.resize(n);
    reach_.resize(n);
    for (std::size_t j = 0; j < n; ++j) {
      Rgb sum;
      for (std::size_t c = 0; c < per; ++c)
        sum = sum + children_.reflected[j * per + c];
      means_[j] = sum * (1.0 / static_cast<double>(per));
      const double longest = polygonDiameter(mesh.corners(mesh.elements[j]));
      reach_[j] = children_.near * longest * children_.near * longest;
    }
    reflected_ = means_;
  }
  for (std::size_t j = 0; j < n; ++j)
    if (maxChannel(reflected_[j]) > 0) shooters_.push_back(j);
  ISOLUX_CHECK(clusters_.opening >= 0 && clusters_.opening < 1);
  if (clusters_.opening > 0) {
    // One tree per surface over its run of shooters (the elements are in
    // surface order).
    roots_.assign(mesh.surfaceCount(), -1);
    treeOrder_.resize(shooters_.size());
    for (std::size_t k = 0; k < shooters_.size(); ++k)
      treeOrder_[k] = static_cast<std::uint32_t>(k);
    for (std::size_t begin = 0; begin < shooters_.size();) {
      const int surface = mesh.elements[shooters_[begin]].surface;
      std::size_t end = begin + 1;
      while (end < shooters_.size() && mesh.elements[shooters_[end]].surface == surface)
        ++end;
      roots_[static_cast<std::size_t>(surface)] =
          buildCluster(static_cast<std::uint32_t>(begin), static_cast<std::uint32_t>(end));
      begin = end;
    }
  }
}

// A node over treeOrder_[begin, end), its children split at the median
// centroid along the longest side of the centroids' box.
std::int32_t IndirectGather::buildCluster(std::uint32_t begin, std::uint32_t end) {
  Cluster node;
  node.begin = begin;
  node.end = end;
  double weight = 0;
  Vec3d weighted{0, 0, 0};
  Vec3d lower{1e300, 1e300, 1e300}, upper{-1e300, -1e300, -1e300};
  for (std::uint32_t i = begin; i < end; ++i) {
    const std::size_t j = shooters_[treeOrder_[i]];
    const RadiosityElement& e = mesh_.elements[j];
    const Rgb power = reflected_[j] * e.area;
    node.power = node.power + power;
    const double w = power.r + power.g + power.b;
    weight += w;
    weighted = weighted + w * e.centroid;
    lower = {std::min(lower.x, e.centroid.x), std::min(lower.y, e.centroid.y),
             std::min(lower.z, e.centroid.z)};
    upper = {std::max(upper.x, e.centroid.x), std::max(upper.y, e.centroid.y),
             std::max(upper.z, e.centroid.z)};
    if (!reach_.empty()) node.reach = std::max(node.reach, std::sqrt(reach_[j]));
  }
  node.centre = weighted / weight;
  double nearest = 1e300;
  const auto addMoment = [&](const Vec3d& u, double w) {
    node.moment[0] += w * u.x * u.x;
    node.moment[1] += w * u.y * u.y;
    node.moment[2] += w * u.z * u.z;
    node.moment[3] += w * u.x * u.y;
    node.moment[4] += w * u.x * u.z;
    node.moment[5] += w * u.y * u.z;
  };
  for (std::uint32_t i = begin; i < end; ++i) {
    const std::size_t j = shooters_[treeOrder_[i]];
    const RadiosityElement& e = mesh_.elements[j];
    const Rgb power = reflected_[j] * e.area;
    const double w = (power.r + power.g + power.b) / weight;
    // The triangle's moment about c: its centroid's, plus its own about
    // the centroid (per unit area, the sum of d d^T over its corners'
    // offsets d from the centroid, over 12).
    addMoment(e.centroid - node.centre, w);
    for (const Vec3d& c : mesh_.corners(e)) {
      node.radius = std::max(node.radius, length(c - node.centre));
      addMoment(c - e.centroid, w / 12);
    }
    const double d = lengthSquared(e.centroid - node.centre);
    if (d < nearest) {
      nearest = d;
      node.representative = treeOrder_[i];
    }
  }
  const auto index = static_cast<std::int32_t>(nodes_.size());
  nodes_.push_back(node);
  if (end - begin < 2) return index;
  const Vec3d side = upper - lower;
  const int axis = side.x >= side.y && side.x >= side.z ? 0 : side.y >= side.z ? 1 : 2;
  const auto coordinate = [&](std::uint32_t k) {
    const Vec3d& c = mesh_.elements[shooters_[k]].centroid;
    return axis == 0 ? c.x : axis == 1 ? c.y : c.z;
  };
  const std::uint32_t middle = begin + (end - begin) / 2;
  std::nth_element(treeOrder_.begin() + begin, treeOrder_.begin() + middle,
                   treeOrder_.begin() + end, [&](std::uint32_t a, std::uint32_t b) {
                     const double ca = coordinate(a), cb = coordinate(b);
                     return ca < cb || (ca == cb && a < b);
                   });
  const std::int32_t left = buildCluster(begin, middle);
  const std::int32_t right = buildCluster(middle, end);
  nodes_[static_cast<std::size_t>(index)].left = left;
  nodes_[static_cast<std::size_t>(index)].right = right;
  return index;
}

// K(c) + tr(H M) / 2 (GatherClusters) for the node at r = c - x from the
// point of normal nx, a = the point's height over the shooter's plane, b
// = nx . r: K = a b / (pi s^2) with s = r . r (a is constant in the
// plane), and H = a / pi (-4 (nx r^T + r nx^T) / s^3 - 4 b I / s^3 +
// 24 b r r^T / s^4).
double IndirectGather::clusterKernel(const Cluster& node, const Vec3d& r, const Vec3d& nx, double a,
                                     double b) {
  const std::array<double, 6>& m = node.moment;
  const auto times = [&](const Vec3d& v) {  // M v
    return Vec3d{m[0] * v.x + m[3] * v.y + m[4] * v.z, m[3] * v.x + m[1] * v.y + m[5] * v.z,
                 m[4] * v.x + m[5] * v.y + m[2] * v.z};
  };
  const double s = dot(r, r);
  const double trace = m[0] + m[1] + m[2];
  const double second = a / std::numbers::pi *
                        (-8 * dot(nx, times(r)) / (s * s * s) - 4 * b * trace / (s * s * s) +
                         24 * b * dot(r, times(r)) / (s * s * s * s));
  return a * b / (std::numbers::pi * s * s) + 0.5 * second;
}

void IndirectGather::clusterCut(std::span<const Vec3d> points, std::span<const int> surfaces,
                                std::span<Rgb> out,
                                std::vector<std::vector<std::uint32_t>>& leaves) const {
  std::atomic<std::size_t> factors = 0, taken = 0;
  parallelFor(std::size_t(0), points.size(), [&](std::size_t v) {
    throwIfCancelled();
    const Vec3d& x = points[v];
    const Vec3d& n = mesh_.normals[static_cast<std::size_t>(surfaces[v])];
    const ReceivingPoint receiver{x, n, surfaces[v], points.subspan(v, 1)};
    std::vector<std::uint32_t>& list = leaves[v];
    list.clear();
    std::vector<std::int32_t> stack;
    std::size_t evaluated = 0, whole = 0;
    Rgb sum;
    const std::size_t hiddenRow = static_cast<std::size_t>(surfaces[v]);
    for (std::size_t s = 0; s < roots_.size(); ++s) {
      if (roots_[s] < 0 || static_cast<int>(s) == surfaces[v]) continue;
      if (hiddenFrom_[s * roots_.size() + hiddenRow]) continue;
      const Vec3d& shooterNormal = mesh_.normals[s];
      // The point's height over the shooter's plane (every centre lies on
      // it): behind it, nothing from this surface reaches the point.
      const double facing =
          dot(shooterNormal, x - nodes_[static_cast<std::size_t>(roots_[s])].centre);
      if (!(facing > 0)) continue;
      stack.assign(1, roots_[s]);
      while (!stack.empty()) {
        const Cluster& node = nodes_[static_cast<std::size_t>(stack.back())];
        stack.pop_back();
        const Vec3d d = node.centre - x;
        const double along = dot(n, d);
        if (along <= -node.radius) continue;  // wholly behind the point's plane
        const double distance = length(d);
        if (node.end - node.begin >= kSmallestCluster &&
            node.radius < clusters_.opening * distance && along > node.radius &&
            distance - node.radius > node.reach) {
          // The visible fractions of its two halves' representatives:
          // where they differ, a shadow's edge crosses the node, and its
          // halves are taken apart.
          const auto visibleOf = [&](const Cluster& half) {
            const RadiosityElement& e = mesh_.elements[shooters_[half.representative]];
            const double unoccluded = polygonFactor(mesh_.corners(e), e.normal, x, n);
            return unoccluded > 0
                       ? std::clamp(shots_[half.representative]->factorAt(receiver) / unoccluded,
                                    0.0, 1.0)
                       : 1.0;
          };
          const Cluster& left = nodes_[static_cast<std::size_t>(node.left)];
          const Cluster& right = nodes_[static_cast<std::size_t>(node.right)];
          const double visibleLeft = visibleOf(left), visibleRight = visibleOf(right);
          evaluated += 2;
          if (std::abs(visibleLeft - visibleRight) > kVisibilityAgreement) {
            stack.push_back(node.right);
            stack.push_back(node.left);
            continue;
          }
          const double wl = luminance(left.power), wr = luminance(right.power);
          const double visible = (wl * visibleLeft + wr * visibleRight) / (wl + wr);
          sum = sum + node.power * (visible * clusterKernel(node, d, n, facing, along));
          ++whole;
          continue;
        }
        if (node.left < 0) {
          list.push_back(treeOrder_[node.begin]);
          continue;
        }
        stack.push_back(node.right);
        stack.push_back(node.left);
      }
    }
    std::sort(list.begin(), list.end());
    out[v] = sum;
    factors += evaluated;
    taken += whole;
  });
  factors_ += factors;
  clustersTaken_ += taken;
}

// Every shooter's shot, prepared for every surface, once for all calls
// (the refinement asks six times: 0.65 s of set-up each on the office).
void IndirectGather::prepare() const {
  std::call_once(prepared_, [&] {
    shots_.resize(shooters_.size());
    parallelFor(std::size_t(0), shooters_.size(), [&](std::size_t k) {
      const RadiosityElement& e = mesh_.elements[shooters_[k]];
      const auto c = mesh_.corners(e);
      shots_[k] =
          visibility_.shot(PolygonEmitter{{c[0], c[1], c[2]}, e.normal, 1.0}, e.surface, mesh_);
    });
    // A surface every one of whose shooters is hidden from surface p (a
    // wall between them) is skipped whole by p's points.
    const std::size_t n = mesh_.surfaceCount();
    hiddenFrom_.assign(n * n, 1);
    for (std::size_t k = 0; k < shooters_.size(); ++k) {
      const std::size_t s = static_cast<std::size_t>(mesh_.elements[shooters_[k]].surface);
      for (std::size_t p = 0; p < n; ++p)
        if (hiddenFrom_[s * n + p] && !shots_[k]->hides(p)) hiddenFrom_[s * n + p] = 0;
    }
  });
}

namespace {

// A piece of another surface close to a point (NearField), with its
// sub-triangles' kernels at the point (NearLeaf, a run of the point's).
struct ClosePiece {
  std::size_t point, shooter, piece;  // piece: element x per + q
  double kernel;                      // G of the whole piece, unoccluded
  std::size_t firstLeaf, leaves;
  double visible = 0;  // V
};
struct NearLeaf {
  std::uint64_t key;
  double kernel;
};

// The shooters of each surface (a run of the gather's shooters: the
// elements are in surface order), their box and largest reach, to pass
// over far surfaces.
struct ShooterRun {
  std::size_t begin = 0, end = 0;
  Vec3d lower{1e300, 1e300, 1e300}, upper{-1e300, -1e300, -1e300};
  double reach = 0;  // m^2
};

// IndirectGather::nearCorrection, stage by stage: each point's close pieces
// and their sub-triangles (halved until small against their distance),
// every sub-triangle's radiosity asked once, each close piece's visible
// fraction from its shot made once, then the sums.
class NearCorrection {
 public:
  NearCorrection(const ElementMesh& mesh, std::span<const std::size_t> shooters,
                 std::span<const double> reach,
                 std::span<const std::unique_ptr<ShotVisibility>> shots,
                 const ElementVisibility& visibility, const GatherChildren& children,
                 std::span<const Vec3d> points, std::span<const int> surfaces,
                 const NearField& near)
      : mesh_(mesh),
        shooters_(shooters),
        reach_(reach),
        shots_(shots),
        visibility_(visibility),
        children_(children),
        points_(points),
        surfaces_(surfaces),
        near_(near),
        per_(static_cast<std::size_t>(children.steps * children.steps)),
        closeAt_(points.size()),
        leavesAt_(points.size()) {}

  std::vector<Rgb> run(const FineRadiosity& fine);

 private:
  std::vector<ShooterRun> shooterRuns() const;
  void findClosePieces(std::size_t v, std::span<const ShooterRun> runs);
  void addLeaves(std::size_t v, const SubPatch& piece, const Vec3d& pieceNormal, ClosePiece& close);
  void findRadiosity(const FineRadiosity& fine);
  void findVisibleFractions();
  std::vector<Rgb> sums() const;
  // Piece `piece` (element x per + q) of its element, in subPatches order.
  SubPatch pieceTriangle(std::size_t piece) const;

  const ElementMesh& mesh_;
  std::span<const std::size_t> shooters_;
  std::span<const double> reach_;
  std::span<const std::unique_ptr<ShotVisibility>> shots_;
  const ElementVisibility& visibility_;
  const GatherChildren& children_;
  std::span<const Vec3d> points_;
  std::span<const int> surfaces_;
  const NearField& near_;
  const std::size_t per_;  // pieces per element
  // Per point, its close pieces (in shooter and piece order) and their
  // sub-triangles.
  std::vector<std::vector<ClosePiece>> closeAt_;
  std::vector<std::vector<NearLeaf>> leavesAt_;
  // Every sub-triangle once (sorted keys), and its radiosity.
  std::vector<std::uint64_t> keys_;
  std::vector<Rgb> radiosity_;
};

std::vector<Rgb> NearCorrection::run(const FineRadiosity& fine) {
  const std::vector<ShooterRun> runs = shooterRuns();
  parallelFor(std::size_t(0), points_.size(), [&](std::size_t v) {
    throwIfCancelled();
    findClosePieces(v, runs);
  });
  findRadiosity(fine);
  findVisibleFractions();
  return sums();
}

std::vector<ShooterRun> NearCorrection::shooterRuns() const {
  std::vector<ShooterRun> runs(mesh_.surfaceCount());
  for (std::size_t k = 0; k < shooters_.size(); ++k) {
    const RadiosityElement& e = mesh_.elements[shooters_[k]];
    ShooterRun& run = runs[static_cast<std::size_t>(e.surface)];
    if (run.end == 0) run.begin = k;
    run.end = k + 1;
    run.reach = std::max(run.reach, reach_[shooters_[k]]);
    for (const Vec3d& c : mesh_.corners(e)) {
      run.lower = {std::min(run.lower.x, c.x), std::min(run.lower.y, c.y),
                   std::min(run.lower.z, c.z)};
      run.upper = {std::max(run.upper.x, c.x), std::max(run.upper.y, c.y),
                   std::max(run.upper.z, c.z)};
    }
  }
  return runs;
}

// Point v's close pieces: of elements of other surfaces within their
// reach, the pieces closer than near.closeness x their size whose kernel
// is not too small.
void NearCorrection::findClosePieces(std::size_t v, std::span<const ShooterRun> runs) {
  const Vec3d& x = points_[v];
  const Vec3d& n = mesh_.normals[static_cast<std::size_t>(surfaces_[v])];
  for (const ShooterRun& run : runs) {
    const Vec3d outside{std::max({run.lower.x - x.x, 0.0, x.x - run.upper.x}),
                        std::max({run.lower.y - x.y, 0.0, x.y - run.upper.y}),
                        std::max({run.lower.z - x.z, 0.0, x.z - run.upper.z})};
    if (run.end == run.begin || lengthSquared(outside) >= run.reach) continue;
    for (std::size_t k = run.begin; k < run.end; ++k) {
      const std::size_t j = shooters_[k];
      const RadiosityElement& e = mesh_.elements[j];
      if (e.surface == surfaces_[v] || lengthSquared(x - e.centroid) >= reach_[j]) continue;
      // Its pieces are its shape at 1 / steps: none is close when the
      // element is not.
      const auto c = mesh_.corners(e);
      if (distanceToTriangle(x, c[0], c[1], c[2]) >=
          near_.closeness * polygonDiameter(c) / children_.steps)
        continue;
      const std::vector<SubPatch> pieces =
          subPatches(std::vector<Vec3d>{c[0], c[1], c[2]}, children_.steps);
      for (std::size_t q = 0; q < per_; ++q) {
        const SubPatch& t = pieces[q];
        if (distanceToTriangle(x, t[0], t[1], t[2]) >= near_.closeness * polygonDiameter(t))
          continue;
        const double g = polygonFactor(t, e.normal, x, n);
        if (!(g > near_.smallest * std::numbers::pi)) continue;
        ClosePiece close{.point = v,
                         .shooter = k,
                         .piece = j * per_ + q,
                         .kernel = g,
                         .firstLeaf = leavesAt_[v].size(),
                         .leaves = 0};
        addLeaves(v, t, e.normal, close);
        closeAt_[v].push_back(close);
      }
    }
  }
}

// A close piece's sub-triangles: halved until smaller than near.ratio x
// their distance from the point (at most near.depth times), each with its
// kernel at the point.
void NearCorrection::addLeaves(std::size_t v, const SubPatch& piece, const Vec3d& pieceNormal,
                               ClosePiece& close) {
  const Vec3d& x = points_[v];
  const Vec3d& n = mesh_.normals[static_cast<std::size_t>(surfaces_[v])];
  std::vector<std::pair<SubPatch, std::uint64_t>> stack;
  stack.assign(1, {piece, subKey(close.piece, 0, 0)});
  while (!stack.empty()) {
    const SubPatch sub = stack.back().first;
    const std::uint64_t key = stack.back().second;
    stack.pop_back();
    const std::uint64_t level = levelOf(key);
    if (level == static_cast<std::uint64_t>(near_.depth) ||
        polygonDiameter(sub) <= near_.ratio * distanceToTriangle(x, sub[0], sub[1], sub[2])) {
      leavesAt_[v].push_back({centroidKey(key), polygonFactor(sub, pieceNormal, x, n)});
      continue;
    }
    for (std::uint64_t i = 4; i-- > 0;)
      stack.push_back({quadrant(sub, i), key + (i << (2 * level)) + (1ull << kPathBits)});
  }
  close.leaves = leavesAt_[v].size() - close.firstLeaf;
}

SubPatch NearCorrection::pieceTriangle(std::size_t piece) const {
  const auto c = mesh_.corners(mesh_.elements[piece / per_]);
  return subPatches(std::vector<Vec3d>{c[0], c[1], c[2]}, children_.steps)[piece % per_];
}

// Every sub-triangle once, its radiosity from `fine`.
void NearCorrection::findRadiosity(const FineRadiosity& fine) {
  for (const std::vector<NearLeaf>& leaves : leavesAt_)
    for (const NearLeaf& l : leaves)
      keys_.push_back(l.key);
  std::sort(keys_.begin(), keys_.end());
  keys_.erase(std::unique(keys_.begin(), keys_.end()), keys_.end());
  std::vector<Vec3d> centroids(keys_.size());
  std::vector<int> on(keys_.size());
  parallelFor(std::size_t(0), keys_.size(), [&](std::size_t i) {
    const std::size_t piece = keys_[i] >> (kLevelBits + kPathBits);
    const SubPatch t = subTriangle(pieceTriangle(piece), keys_[i]);
    centroids[i] = (t[0] + t[1] + t[2]) / 3.0;
    on[i] = mesh_.elements[piece / per_].surface;
  });
  radiosity_ = keys_.empty() ? std::vector<Rgb>{} : fine(centroids, on);
  ISOLUX_CHECK_EQ(radiosity_.size(), keys_.size());
}

// Each close piece's visible fraction at its points: its shot once.
void NearCorrection::findVisibleFractions() {
  std::vector<ClosePiece*> byPiece;
  for (std::vector<ClosePiece>& close : closeAt_)
    for (ClosePiece& c : close)
      byPiece.push_back(&c);
  std::stable_sort(byPiece.begin(), byPiece.end(),
                   [](const ClosePiece* a, const ClosePiece* b) { return a->piece < b->piece; });
  std::vector<std::size_t> groups;  // where each piece's run starts
  for (std::size_t i = 0; i < byPiece.size(); ++i)
    if (i == 0 || byPiece[i]->piece != byPiece[i - 1]->piece) groups.push_back(i);
  groups.push_back(byPiece.size());
  parallelFor(std::size_t(0), groups.size() - 1, [&](std::size_t g) {
    const ClosePiece& first = *byPiece[groups[g]];
    const RadiosityElement& e = mesh_.elements[first.piece / per_];
    const SubPatch t = pieceTriangle(first.piece);
    const PolygonEmitter piece{{t[0], t[1], t[2]}, e.normal, 1.0};
    std::unique_ptr<ShotVisibility> shot = shots_[first.shooter]->part(piece);
    if (!shot) shot = visibility_.shot(piece, e.surface, mesh_);
    for (std::size_t i = groups[g]; i < groups[g + 1]; ++i) {
      ClosePiece& close = *byPiece[i];
      const int surface = surfaces_[close.point];
      const ReceivingPoint receiver{points_[close.point],
                                    mesh_.normals[static_cast<std::size_t>(surface)], surface,
                                    points_.subspan(close.point, 1)};
      close.visible = std::clamp(shot->factorAt(receiver) / close.kernel, 0.0, 1.0);
    }
  });
}

// Per point, over its visible close pieces, V_q (sum of B_t G_t - B_q G_q) / pi.
std::vector<Rgb> NearCorrection::sums() const {
  std::vector<Rgb> out(points_.size());
  parallelFor(std::size_t(0), points_.size(), [&](std::size_t v) {
    throwIfCancelled();
    for (const ClosePiece& close : closeAt_[v]) {
      if (!(close.visible > 0)) continue;
      Rgb sum = children_.reflected[close.piece] * (-close.kernel);
      for (std::size_t l = close.firstLeaf; l < close.firstLeaf + close.leaves; ++l) {
        const NearLeaf& leaf = leavesAt_[v][l];
        const auto at = std::lower_bound(keys_.begin(), keys_.end(), leaf.key) - keys_.begin();
        sum = sum + radiosity_[static_cast<std::size_t>(at)] * leaf.kernel;
      }
      out[v] = out[v] + sum * (close.visible / std::numbers::pi);
    }
  });
  return out;
}

}  // namespace

std::vector<Rgb> IndirectGather::nearCorrection(std::span<const Vec3d> points,
                                                std::span<const int> surfaces,
                                                const FineRadiosity& fine,
                                                const NearField& near) const {
  ISOLUX_CHECK_EQ(points.size(), surfaces.size());
  ISOLUX_CHECK(near.depth >= 0 && 2 * near.depth <= kPathBits);
  if (children_.steps <= 0 || points.empty()) return std::vector<Rgb>(points.size());
  prepare();
  return NearCorrection(mesh_, shooters_, reach_, shots_, visibility_, children_, points, surfaces,
                        near)
      .run(fine);
}

std::vector<Rgb> IndirectGather::at(std::span<const Vec3d> points,
                                    std::span<const int> surfaces) const {
  ISOLUX_CHECK_EQ(points.size(), surfaces.size());
  const std::size_t count = points.size();
  std::vector<Rgb> out(count);
  gathered_ += count;
  if (count == 0) return out;
  prepare();
  const double before = static_cast<double>(gathered_ - count);
  if (clusters_.opening <= 0) {
    gatherBlock(points, surfaces, out, nullptr, before, static_cast<double>(count));
    return out;
  }
  // With clusters, in blocks of points: each point's list of shooters
  // taken one by one is kept for its block only.
  constexpr std::size_t kBlock = 8192;
  std::vector<std::vector<std::uint32_t>> leaves;
  for (std::size_t first = 0; first < count; first += kBlock) {
    const std::size_t size = std::min(kBlock, count - first);
    leaves.resize(size);
    const std::span<Rgb> block = std::span<Rgb>(out).subspan(first, size);
    clusterCut(points.subspan(first, size), surfaces.subspan(first, size), block, leaves);
    gatherBlock(points.subspan(first, size), surfaces.subspan(first, size), block, &leaves,
                before + static_cast<double>(first), static_cast<double>(size));
  }
  return out;
}

// Adds to `out` each point's light from the shooters one by one: all of
// them, or those of its list in `leaves`. Progress: `before` points were
// gathered before this block of `total`.
void IndirectGather::gatherBlock(std::span<const Vec3d> points, std::span<const int> surfaces,
                                 std::span<Rgb> out,
                                 const std::vector<std::vector<std::uint32_t>>* leaves,
                                 double before, double total) const {
  const std::size_t count = points.size();
  // Shots in batches (their set-up in parallel), each batch received by
  // chunks of points in parallel; a point adds the batch's shots in order.
  constexpr std::size_t kBatch = 16, kChunk = 16;
  const std::size_t chunks = (count + kChunk - 1) / kChunk;
  std::vector<char> receivers(mesh_.surfaceCount(), 0);
  for (int s : surfaces)
    receivers[static_cast<std::size_t>(s)] = 1;
  // Per point, where its list stands.
  std::vector<std::size_t> cursor(leaves ? count : 0, 0);
  std::atomic<std::size_t> factors = 0;
  std::vector<std::unique_ptr<ShotVisibility>> subBatch;
  const std::size_t per =
      children_.steps > 0 ? static_cast<std::size_t>(children_.steps * children_.steps) : 0;
  for (std::size_t first = 0; first < shooters_.size(); first += kBatch) {
    throwIfCancelled();
    const std::size_t size = std::min(kBatch, shooters_.size() - first);
    const std::span<const std::unique_ptr<ShotVisibility>> batch(shots_.data() + first, size);
    // The pieces of the elements near some point of this call, each
    // sharing its element's culling where the strategy can.
    subBatch.clear();
    subBatch.resize(size * per);
    if (per > 0) {
      parallelFor(std::size_t(0), size, [&](std::size_t k) {
        const std::size_t j = shooters_[first + k];
        const Vec3d& centre = mesh_.elements[j].centroid;
        if (std::none_of(points.begin(), points.end(),
                         [&](const Vec3d& p) { return lengthSquared(p - centre) < reach_[j]; }))
          return;
        const RadiosityElement& e = mesh_.elements[j];
        const auto c = mesh_.corners(e);
        const std::vector<SubPatch> pieces =
            subPatches(std::vector<Vec3d>{c[0], c[1], c[2]}, children_.steps);
        for (std::size_t q = 0; q < per; ++q) {
          const PolygonEmitter piece{{pieces[q][0], pieces[q][1], pieces[q][2]}, e.normal, 1.0};
          std::unique_ptr<ShotVisibility> shot = batch[k]->part(piece);
          subBatch[k * per + q] =
              shot ? std::move(shot) : visibility_.shot(piece, e.surface, mesh_, receivers);
        }
      });
    }
    parallelFor(
        tbb::blocked_range<std::size_t>(0, chunks, 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          std::size_t evaluated = 0;
          for (std::size_t c = range.begin(); c < range.end(); ++c) {
            const std::size_t end = std::min(count, (c + 1) * kChunk);
            for (std::size_t v = c * kChunk; v < end; ++v) {
              const int surface = surfaces[v];
              const ReceivingPoint receiver{points[v],
                                            mesh_.normals[static_cast<std::size_t>(surface)],
                                            surface, points.subspan(v, 1)};
              const auto add = [&](std::size_t k) {
                const std::size_t j = shooters_[first + k];
                if (per > 0 && lengthSquared(points[v] - mesh_.elements[j].centroid) < reach_[j]) {
                  for (std::size_t q = 0; q < per; ++q) {
                    const double f = subBatch[k * per + q]->factorAt(receiver) / std::numbers::pi;
                    if (f > 0) out[v] = out[v] + children_.reflected[j * per + q] * f;
                  }
                  evaluated += per;
                  return;
                }
                const double f = batch[k]->factorAt(receiver) / std::numbers::pi;
                if (f > 0) out[v] = out[v] + reflected_[j] * f;
                ++evaluated;
              };
              if (!leaves) {
                for (std::size_t k = 0; k < size; ++k)
                  add(k);
                continue;
              }
              const std::vector<std::uint32_t>& list = (*leaves)[v];
              for (std::size_t& at = cursor[v]; at < list.size() && list[at] < first + size; ++at)
                add(list[at] - first);
            }
          }
          factors += evaluated;
        },
        tbb::simple_partitioner());
    if (progress_)
      progress_(before +
                total * static_cast<double>(first + size) / static_cast<double>(shooters_.size()));
  }
  factors_ += factors;
}

}  // namespace isolux
