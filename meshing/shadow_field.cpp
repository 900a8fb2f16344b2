#include "meshing/shadow_field.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <tuple>
#include <unordered_map>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/cancellation.h"
#include "core/parallel.h"
#include "meshing/discontinuity_mesh_impl.h"
#include "meshing/segment_grid.h"

namespace isolux {

using namespace exact;

double ShadowField::at(const Vec2d& p) const {
  for (const ShadowTriangle& t : triangles) {
    const Vec2d& a = points[static_cast<std::size_t>(t.nodes[0])];
    const Vec2d& b = points[static_cast<std::size_t>(t.nodes[1])];
    const Vec2d& c = points[static_cast<std::size_t>(t.nodes[2])];
    const double det = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (det == 0) continue;
    const double l1 = ((p.x - a.x) * (c.y - a.y) - (p.y - a.y) * (c.x - a.x)) / det;
    const double l2 = ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) / det;
    const double l0 = 1 - l1 - l2;
    const double slack = -1e-12;
    if (l0 < slack || l1 < slack || l2 < slack) continue;
    const std::array<double, 6>& v = t.values;
    if (t.degree == 1) return l0 * v[0] + l1 * v[1] + l2 * v[2];
    return l0 * (2 * l0 - 1) * v[0] + l1 * (2 * l1 - 1) * v[1] + l2 * (2 * l2 - 1) * v[2] +
           4 * (l0 * l1 * v[3] + l1 * l2 * v[4] + l2 * l0 * v[5]);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

namespace {

using ValueFunction = std::function<double(int face, const Vec2d& point)>;
using UmbraFunction = std::function<bool(int face)>;

// The quadratic triangle's value at barycentric (l0, l1, l2).
double quadratic(const std::array<double, 6>& v, double l0, double l1, double l2) {
  return l0 * (2 * l0 - 1) * v[0] + l1 * (2 * l1 - 1) * v[1] + l2 * (2 * l2 - 1) * v[2] +
         4 * (l0 * l1 * v[3] + l1 * l2 * v[4] + l2 * l0 * v[5]);
}

// A hash of small integer tuples (node and face ids), for the value and
// decision tables that every round looks up once per triangle: hashed, not
// ordered, as nothing iterates over them.
struct IdsHash {
  template <class... Ids>
  std::size_t operator()(const std::tuple<Ids...>& ids) const {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    std::apply(
        [&](auto... id) {
          ((h = (h ^ static_cast<std::uint64_t>(static_cast<std::uint32_t>(id))) *
                0xff51afd7ed558ccdull),
           ...);
        },
        ids);
    return static_cast<std::size_t>(h ^ (h >> 32));
  }
  std::size_t operator()(const std::pair<int, int>& ids) const {
    return (*this)(std::make_tuple(ids.first, ids.second));
  }
};

// A vertex's value: (its point, the face asking on a D0 line or -1).
using VertexKey = std::pair<int, int>;
// An edge midpoint's: (its lower and higher point, the face or -1).
using MidpointKey = std::tuple<int, int, int>;
// A triangle's: (its sorted points, its face).
using TriangleKey = std::tuple<int, int, int, int>;

// What was decided about one triangle (kept while it survives refinement).
struct Decision {
  ShadowTriangle triangle;
  std::array<bool, 3> split{};  // edges 01, 12, 20 to split
};

// How far a triangle's interpolants miss its check values, each miss over
// the tolerance allowed there (<= 1: within it).
struct Misses {
  double linear = 0, quadratic = 0;
  std::array<double, 3> edges{};  // the linear miss at the midpoints of edges 01, 12, 20
  double worstAllowed = 1e300;    // the smallest allowance at the check points, W/m^2
};

// One value to find in a round's parallel evaluation.
struct Request {
  int face;
  Vec2d point;     // the node or check point as found
  Vec2d centroid;  // of the triangle that asked
  bool node;       // a vertex or midpoint (moved inward), or a check point
  double* slot;    // where the value goes (a map entry, stable)
};

// The edges to split this round, by their sorted points: each edge once,
// in the order of its points.
using Splits = std::map<std::pair<int, int>, std::pair<Cdt::Vertex_handle, Cdt::Vertex_handle>>;

// The check points of a triangle (barycentric): (2/3, 1/6, 1/6) and its
// permutations; in a large triangle (longest edge above largeEdge of the
// diameter) also (0.9, 0.05, 0.05) and its permutations, near the corners,
// where a quadratic through the nodes can miss a feature that the middle
// checks do not see (a penumbra triangle beside a box's corner, far off
// near its vertex and within the tolerance at the middle checks). Moved off
// the D0 lines.
constexpr std::array<std::array<double, 3>, 6> kChecks = {{{2.0 / 3, 1.0 / 6, 1.0 / 6},
                                                           {1.0 / 6, 2.0 / 3, 1.0 / 6},
                                                           {1.0 / 6, 1.0 / 6, 2.0 / 3},
                                                           {0.9, 0.05, 0.05},
                                                           {0.05, 0.9, 0.05},
                                                           {0.05, 0.05, 0.9}}};

double diameterOf(const std::vector<Vec2d>& outline) {
  double diameter = 0;
  for (const Vec2d& a : outline)
    for (const Vec2d& b : outline)
      diameter = std::max(diameter, std::hypot(a.x - b.x, a.y - b.y));
  return diameter;
}

// The D0 segments of the mesh (occluders standing on the receiver), without
// the degenerate ones.
std::vector<SegmentGrid::Segment> contactSegments(std::span<const DiscontinuitySegment> segments) {
  std::vector<SegmentGrid::Segment> contacts;
  for (const DiscontinuitySegment& segment : segments)
    if (segment.type == EventType::kD0 &&
        (segment.a.x != segment.b.x || segment.a.y != segment.b.y))
      contacts.push_back({segment.a, segment.b});
  return contacts;
}

std::array<Cdt::Vertex_handle, 3> verticesOf(Cdt::Face_handle f) {
  return {f->vertex(0), f->vertex(1), f->vertex(2)};
}

Vec2d centroidOf(const std::array<Vec2d, 3>& p) {
  return {(p[0].x + p[1].x + p[2].x) / 3, (p[0].y + p[1].y + p[2].y) / 3};
}

std::pair<int, int> edgeKey(int a, int b) {
  return std::make_pair(std::min(a, b), std::max(a, b));
}

// A decided triangle with its nodes rotated so that `firstNode` comes first
// (the decision may have been made with the same vertices in another
// rotation).
ShadowTriangle rotatedTo(const ShadowTriangle& t, int firstNode) {
  const std::array<int, 3> stored = {t.nodes[0], t.nodes[1], t.nodes[2]};
  int shift = 0;
  while (stored[static_cast<std::size_t>(shift)] != firstNode)
    ++shift;
  if (shift == 0) return t;
  ShadowTriangle r = t;
  for (int i = 0; i < 3; ++i) {
    r.nodes[static_cast<std::size_t>(i)] = stored[static_cast<std::size_t>((i + shift) % 3)];
    r.values[static_cast<std::size_t>(i)] = t.values[static_cast<std::size_t>((i + shift) % 3)];
    r.values[static_cast<std::size_t>(i) + 3] =
        t.values[static_cast<std::size_t>((i + shift) % 3) + 3];
  }
  return r;
}

// The reconstruction of reconstructShadowField, stage by stage. The seed
// (Sec. 7) plans discontinuity meshing with structured sampling applied
// face by face, and triangular interpolants instead of tensor products;
// each refinement round follows Sec. 5's principle on a triangle: fit an
// interpolant (the linear one, then the quadratic), bound its error at
// check points against the relative tolerance (Sec. 5, with the floor of
// Sec. 6's error metric), and subdivide only what fails, every value ever
// computed kept for the later rounds and the result. Per round:
//  - evaluate: the values the round's new triangles need, in parallel;
//  - decide: each new triangle's degree, error estimate and edges to split;
//  - split: the edges' midpoints inserted and the new triangles labelled.
// Then the field is collected and made conforming (linear triangles beside
// quadratic ones follow their parabolas along the shared edges).
//
// Only across a D0 line (an occluder standing on the receiver) does the
// function jump. A point closer to one than 1e-8 of the receiver's diameter
// is moved off it, perpendicularly, to that distance on the side of the
// triangle's centroid (or, for a triangle too thin to tell, of the face's
// interior point), and off every other D0 line near it (a box's corner):
// 100x the edge-on tolerance of backprojection, so that the standing
// occluder is seen on the right side even from a sliver triangle along it;
// far below any tolerance of the field. A node on a D0 line has one value
// per face (each side's limit); elsewhere a node has one value, whichever
// face asks first (the faces' values agree there, up to the structured
// reconstruction's error where a lit face meets another).
class ShadowFieldBuilder {
 public:
  ShadowFieldBuilder(DiscontinuityMesh& mesh, const ValueFunction& value,
                     const UmbraFunction& umbra, const ShadowFieldOptions& options)
      : mesh_(mesh),
        impl_(mesh.implementation()),
        cdt_(impl_.cdt),
        value_(value),
        umbra_(umbra),
        options_(options),
        diameter_(diameterOf(impl_.receiver.outer)),
        minEdge_(options.minEdge * diameter_),
        largeEdge_(options.largeEdge * diameter_),
        nudge_(1e-8 * diameter_),
        onLine_(1e-9 * diameter_),
        // Only the D0 segments near a point matter (within nudge_; a point
        // moved off several stays within a few nudges of where it was), so
        // they are looked up in a grid, with room to spare: the same
        // segments in the same order decide as when all were scanned.
        contacts_(contactSegments(impl_.segments), 64 * nudge_),
        emax_(options.referenceMax) {
    field_.points = impl_.triangulation.points;
  }

  ShadowField build();

 private:
  // Points and where a value is kept.
  const Vec2d& pointOf(Cdt::Vertex_handle v) const;
  Vec2d midpointOf(Cdt::Vertex_handle a, Cdt::Vertex_handle b) const;
  double contactDistance(const Vec2d& p) const;
  const SegmentGrid::Segment& contact(int k) const;
  Vec2d offContacts(Vec2d p, const Vec2d& centroid, int face) const;
  Vec2d inward(const Vec2d& p, const Vec2d& centroid, int face) const;
  int sideOf(Cdt::Vertex_handle v, int face);
  VertexKey vertexKey(Cdt::Vertex_handle v, int face);
  MidpointKey midpointKey(Cdt::Vertex_handle a, Cdt::Vertex_handle b, int face) const;
  TriangleKey triangleKey(const std::array<int, 3>& ids, int face) const;
  int checkCount(const std::array<Vec2d, 3>& p) const;
  static Vec2d checkAt(const std::array<Vec2d, 3>& p, int i);
  double allowed(double v) const;

  // Evaluate.
  double evaluate(int face, const Vec2d& p);
  double atVertex(Cdt::Vertex_handle v, int face, const Vec2d& centroid);
  double atMidpoint(Cdt::Vertex_handle a, Cdt::Vertex_handle b, int face, const Vec2d& centroid);
  std::vector<Request> requestsOf(std::span<const Cdt::Face_handle> fresh);
  void addRequests(Cdt::Face_handle f, int face, const TriangleKey& key,
                   std::vector<Request>& requests);
  void evaluateRound(std::span<const Cdt::Face_handle> fresh);
  // Decide (and estimate the error).
  Splits decideRound(std::span<const Cdt::Face_handle> fresh);
  int decide(Cdt::Face_handle f, int face, const std::array<int, 3>& ids, const TriangleKey& key);
  Misses estimate(const std::array<double, 6>& values, const TriangleKey& key,
                  const std::array<Vec2d, 3>& p) const;
  std::array<bool, 3> edgesToSplit(const std::array<Vec2d, 3>& p,
                                   const std::array<double, 3>& edgeMiss) const;
  // Split.
  std::vector<Cdt::Face_handle> receiverTriangles() const;
  std::vector<Cdt::Face_handle> split(const Splits& splits);
  std::vector<Cdt::Face_handle> trianglesAround(std::span<const Cdt::Vertex_handle> inserted);
  // The field.
  void collectTriangles();
  void makeConforming();
  void addMidpointNodes();

  DiscontinuityMesh& mesh_;
  DiscontinuityMesh::Impl& impl_;
  Cdt& cdt_;
  const ValueFunction& value_;
  const UmbraFunction& umbra_;
  const ShadowFieldOptions& options_;
  const double diameter_;   // of the receiver's outline, m
  const double minEdge_;    // edges shorter are not split, m
  const double largeEdge_;  // triangles with a longer edge get the corner checks, m
  const double nudge_;      // how far points are moved off D0 lines, m
  const double onLine_;     // a node nearer a D0 line is on it, m
  const SegmentGrid contacts_;

  ShadowField field_;
  double emax_;  // the largest |value| seen (or the reference maximum), W/m^2
  // Values by (vertex, face) and by (edge, face): a vertex on a D0 line has
  // one value per side.
  std::unordered_map<VertexKey, double, IdsHash> vertexValues_;
  std::unordered_map<MidpointKey, double, IdsHash> midpointValues_;
  std::unordered_map<TriangleKey, std::array<double, 6>, IdsHash> checkValues_;
  std::vector<signed char> vertexOnContact_;  // per point: -1 unknown, 0, 1
  // Decisions by triangle (its sorted vertices and face): each triangle of
  // the triangulation also keeps its decision's index (TriangleInfo), so a
  // round looks up only the triangles the last insertions made.
  std::vector<Decision> decisions_;
  std::unordered_map<TriangleKey, int, IdsHash> decisionOf_;
};

ShadowField ShadowFieldBuilder::build() {
  // The triangles decided each round: at first all, then only those the
  // last round's insertions made (a triangle with an edge to split never
  // survives the round: the midpoint lands on that edge, or the edge was
  // flipped by an earlier insertion, which remade the triangle too).
  std::vector<Cdt::Face_handle> fresh = receiverTriangles();
  for (field_.rounds = 1;; ++field_.rounds) {
    evaluateRound(fresh);
    const Splits splits = decideRound(fresh);
    if (splits.empty() || field_.rounds >= options_.maxRounds ||
        cdt_.number_of_vertices() + splits.size() > options_.maxVertices)
      break;
    fresh = split(splits);
  }
  collectTriangles();
  makeConforming();
  addMidpointNodes();
  field_.maxValue = emax_;
  return std::move(field_);
}

// A vertex's point and an edge's midpoint in doubles, from the points list
// (converting the exact points again would cost more than the arithmetic;
// the exact midpoint is only needed where it is inserted).
const Vec2d& ShadowFieldBuilder::pointOf(Cdt::Vertex_handle v) const {
  return field_.points[static_cast<std::size_t>(v->info())];
}

Vec2d ShadowFieldBuilder::midpointOf(Cdt::Vertex_handle a, Cdt::Vertex_handle b) const {
  const Vec2d& p = pointOf(a);
  const Vec2d& q = pointOf(b);
  return Vec2d{0.5 * (p.x + q.x), 0.5 * (p.y + q.y)};
}

// (Indices and plain references rather than a transform view and structured
// bindings: clang 14, which builds the fuzzers, accepts neither over
// libstdc++ 12's ranges.)
const SegmentGrid::Segment& ShadowFieldBuilder::contact(int k) const {
  return contacts_.segments()[static_cast<std::size_t>(k)];
}

// The distance from p to the nearest D0 segment (or more than nudge_).
double ShadowFieldBuilder::contactDistance(const Vec2d& p) const {
  double best = 1e300;
  for (const int k : contacts_.near(p)) {
    const Vec2d &a = contact(k).first, &b = contact(k).second;
    const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
    const double t = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0);
    best = std::min(best, std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy));
  }
  return best;
}

// p moved off the D0 lines near it, towards `centroid`'s side.
Vec2d ShadowFieldBuilder::offContacts(Vec2d p, const Vec2d& centroid, int face) const {
  for (const int k : contacts_.near(p)) {
    const Vec2d &a = contact(k).first, &b = contact(k).second;
    const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
    const double t = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0);
    if (!(std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy) < nudge_)) continue;
    const double l = std::sqrt(l2);
    Vec2d normal{-dy / l, dx / l};
    auto side = [&](const Vec2d& q) { return normal.x * (q.x - a.x) + normal.y * (q.y - a.y); };
    double reference = side(centroid);
    if (std::abs(reference) <= nudge_) {
      reference = side(mesh_.faces()[static_cast<std::size_t>(face)].interior);
    }
    if (reference < 0) normal = {-normal.x, -normal.y};
    const double distance = normal.x * (p.x - a.x) + normal.y * (p.y - a.y);
    if (distance < nudge_)
      p = {p.x + (nudge_ - distance) * normal.x, p.y + (nudge_ - distance) * normal.y};
  }
  return p;
}

// A node moves towards the triangle's centroid by nudge_ (half the way in a
// smaller triangle), then off the D0 lines.
Vec2d ShadowFieldBuilder::inward(const Vec2d& p, const Vec2d& centroid, int face) const {
  const double dx = centroid.x - p.x, dy = centroid.y - p.y;
  const double distance = std::hypot(dx, dy);
  Vec2d q = p;
  if (distance > 0) {
    const double step = std::min(nudge_, 0.5 * distance) / distance;
    q = {p.x + step * dx, p.y + step * dy};
  }
  return contacts_.empty() ? q : offContacts(q, centroid, face);
}

// The face whose value a vertex keeps: `face` on a D0 line, else -1 (one
// value for all).
int ShadowFieldBuilder::sideOf(Cdt::Vertex_handle v, int face) {
  const std::size_t id = static_cast<std::size_t>(v->info());
  if (vertexOnContact_.size() <= id) vertexOnContact_.resize(id + 1, -1);
  if (vertexOnContact_[id] < 0)
    vertexOnContact_[id] = contactDistance(pointOf(v)) <= onLine_ ? 1 : 0;
  return vertexOnContact_[id] ? face : -1;
}

VertexKey ShadowFieldBuilder::vertexKey(Cdt::Vertex_handle v, int face) {
  return std::make_pair(v->info(), sideOf(v, face));
}

MidpointKey ShadowFieldBuilder::midpointKey(Cdt::Vertex_handle a, Cdt::Vertex_handle b,
                                            int face) const {
  return std::make_tuple(std::min(a->info(), b->info()), std::max(a->info(), b->info()),
                         contactDistance(midpointOf(a, b)) <= onLine_ ? face : -1);
}

TriangleKey ShadowFieldBuilder::triangleKey(const std::array<int, 3>& ids, int face) const {
  std::array<int, 3> sorted = ids;
  std::sort(sorted.begin(), sorted.end());
  return std::make_tuple(sorted[0], sorted[1], sorted[2], face);
}

// 6 check points in a large triangle, else 3 (kChecks).
int ShadowFieldBuilder::checkCount(const std::array<Vec2d, 3>& p) const {
  double longest = 0;
  for (int i = 0; i < 3; ++i) {
    const Vec2d& a = p[static_cast<std::size_t>(i)];
    const Vec2d& b = p[static_cast<std::size_t>((i + 1) % 3)];
    longest = std::max(longest, std::hypot(b.x - a.x, b.y - a.y));
  }
  return longest > largeEdge_ ? 6 : 3;
}

Vec2d ShadowFieldBuilder::checkAt(const std::array<Vec2d, 3>& p, int i) {
  const std::array<double, 3>& l = kChecks[static_cast<std::size_t>(i)];
  return Vec2d{l[0] * p[0].x + l[1] * p[1].x + l[2] * p[2].x,
               l[0] * p[0].y + l[1] * p[1].y + l[2] * p[2].y};
}

// The error allowed where the function is v: relative, with a floor of the
// largest value seen (the seed's error metric, sampling/face_error.h).
double ShadowFieldBuilder::allowed(double v) const {
  return options_.tolerance * std::max(std::abs(v), options_.floor * emax_);
}

double ShadowFieldBuilder::evaluate(int face, const Vec2d& p) {
  ++field_.evaluations;
  const double v = value_(face, p);
  emax_ = std::max(emax_, std::abs(v));
  return v;
}

// A node's value, found by this round's evaluateRound (or found now).
double ShadowFieldBuilder::atVertex(Cdt::Vertex_handle v, int face, const Vec2d& centroid) {
  const VertexKey key = vertexKey(v, face);
  const auto it = vertexValues_.find(key);
  if (it != vertexValues_.end()) return it->second;
  return vertexValues_[key] = evaluate(face, inward(pointOf(v), centroid, face));
}

double ShadowFieldBuilder::atMidpoint(Cdt::Vertex_handle a, Cdt::Vertex_handle b, int face,
                                      const Vec2d& centroid) {
  const Vec2d p = midpointOf(a, b);
  const MidpointKey key = midpointKey(a, b, face);
  const auto it = midpointValues_.find(key);
  if (it != midpointValues_.end()) return it->second;
  return midpointValues_[key] = evaluate(face, inward(p, centroid, face));
}

// Each round's new values are evaluated in parallel before the triangles
// are decided (the decisions only read them): the points are found in the
// triangulation's order, the first triangle to ask for a node deciding
// where it is evaluated (as the decisions would), so the result does not
// depend on the threads. A request's point is moved off the D0 lines (and
// a node towards its triangle's centroid) in the parallel part too: those
// moves only read the grid of D0 lines.
void ShadowFieldBuilder::evaluateRound(std::span<const Cdt::Face_handle> fresh) {
  const std::vector<Request> requests = requestsOf(fresh);
  parallelFor(tbb::blocked_range<std::size_t>(0, requests.size(), 16),
              [&](const tbb::blocked_range<std::size_t>& range) {
                throwIfCancelled();  // a large receiver's rounds take seconds
                for (std::size_t k = range.begin(); k != range.end(); ++k) {
                  const Request& r = requests[k];
                  const Vec2d q = r.node              ? inward(r.point, r.centroid, r.face)
                                  : contacts_.empty() ? r.point
                                                      : offContacts(r.point, r.centroid, r.face);
                  *r.slot = value_(r.face, q);
                }
              });
  field_.evaluations += requests.size();
  for (const Request& r : requests)
    emax_ = std::max(emax_, std::abs(*r.slot));
}

// The values the fresh triangles need and nobody has found yet, each with
// its slot in the value tables (made now, filled by the evaluation).
std::vector<Request> ShadowFieldBuilder::requestsOf(std::span<const Cdt::Face_handle> fresh) {
  std::vector<Request> requests;
  for (const Cdt::Face_handle& f : fresh) {
    const int face = f->info().face;
    if (face < 0 || f->info().decision >= 0) continue;
    const std::array<Cdt::Vertex_handle, 3> v = verticesOf(f);
    const TriangleKey key = triangleKey({v[0]->info(), v[1]->info(), v[2]->info()}, face);
    if (const auto known = decisionOf_.find(key); known != decisionOf_.end()) {
      f->info().decision = known->second;  // the same triangle made again
      continue;
    }
    if (umbra_(face)) continue;
    addRequests(f, face, key, requests);
  }
  return requests;
}

// One triangle's requests: its vertices and edge midpoints (in edge order),
// then its check points.
void ShadowFieldBuilder::addRequests(Cdt::Face_handle f, int face, const TriangleKey& key,
                                     std::vector<Request>& requests) {
  const std::array<Cdt::Vertex_handle, 3> v = verticesOf(f);
  const std::array<Vec2d, 3> p = {pointOf(v[0]), pointOf(v[1]), pointOf(v[2])};
  const Vec2d centroid = centroidOf(p);
  for (int i = 0; i < 3; ++i) {
    const Cdt::Vertex_handle a = v[static_cast<std::size_t>(i)];
    const Cdt::Vertex_handle b = v[static_cast<std::size_t>((i + 1) % 3)];
    const VertexKey vkey = vertexKey(a, face);
    if (!vertexValues_.count(vkey)) {
      double& slot = vertexValues_[vkey];
      requests.push_back(
          {.face = face, .point = pointOf(a), .centroid = centroid, .node = true, .slot = &slot});
    }
    const MidpointKey mkey = midpointKey(a, b, face);
    if (!midpointValues_.count(mkey)) {
      double& slot = midpointValues_[mkey];
      requests.push_back({.face = face,
                          .point = midpointOf(a, b),
                          .centroid = centroid,
                          .node = true,
                          .slot = &slot});
    }
  }
  if (!checkValues_.count(key)) {
    std::array<double, 6>& slots = checkValues_[key];
    const int count = checkCount(p);
    for (int i = 0; i < count; ++i)
      requests.push_back({.face = face,
                          .point = checkAt(p, i),
                          .centroid = centroid,
                          .node = false,
                          .slot = &slots[static_cast<std::size_t>(i)]});
  }
}

// Every fresh triangle's decision (made now where it has none), and the
// edges they split.
Splits ShadowFieldBuilder::decideRound(std::span<const Cdt::Face_handle> fresh) {
  Splits splits;
  for (const Cdt::Face_handle& f : fresh) {
    const int face = f->info().face;
    const std::array<Cdt::Vertex_handle, 3> v = verticesOf(f);
    const std::array<int, 3> ids = {v[0]->info(), v[1]->info(), v[2]->info()};
    if (f->info().decision < 0) {
      const TriangleKey key = triangleKey(ids, face);
      if (const auto known = decisionOf_.find(key); known != decisionOf_.end())
        f->info().decision = known->second;
      else
        f->info().decision = decide(f, face, ids, key);
    }
    const Decision& d = decisions_[static_cast<std::size_t>(f->info().decision)];
    for (int i = 0; i < 3; ++i) {
      if (!d.split[static_cast<std::size_t>(i)]) continue;
      // The decision's edge i joins its nodes i and i + 1.
      const int na = d.triangle.nodes[static_cast<std::size_t>(i)];
      const int nb = d.triangle.nodes[static_cast<std::size_t>((i + 1) % 3)];
      const Cdt::Vertex_handle a = v[0]->info() == na ? v[0] : v[1]->info() == na ? v[1] : v[2];
      const Cdt::Vertex_handle b = v[0]->info() == nb ? v[0] : v[1]->info() == nb ? v[1] : v[2];
      splits[{std::min(na, nb), std::max(na, nb)}] = {a, b};
    }
  }
  return splits;
}

// A new triangle's decision: its values (found by this round's
// evaluateRound), degree, error estimate and the edges to split; stored,
// and its index returned. Linear if the chord meets the midpoints and the
// plane the check points, else quadratic (six nodes) if that meets the
// check points, else the edges that miss are split.
int ShadowFieldBuilder::decide(Cdt::Face_handle f, int face, const std::array<int, 3>& ids,
                               const TriangleKey& key) {
  Decision d;
  ShadowTriangle& t = d.triangle;
  t.face = face;
  t.nodes = {ids[0], ids[1], ids[2], -1, -1, -1};
  if (!umbra_(face)) {
    const std::array<Cdt::Vertex_handle, 3> v = verticesOf(f);
    const std::array<Vec2d, 3> p = {pointOf(v[0]), pointOf(v[1]), pointOf(v[2])};
    const Vec2d centroid = centroidOf(p);
    for (int i = 0; i < 3; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      t.values[k] = atVertex(v[k], face, centroid);
      t.values[k + 3] = atMidpoint(v[k], v[(k + 1) % 3], face, centroid);
    }
    const Misses miss = estimate(t.values, key, p);
    if (miss.linear <= 1) {
      t.degree = 1;
      t.errorEstimate = miss.linear * miss.worstAllowed;
    } else {
      t.degree = 2;
      t.errorEstimate = miss.quadratic * miss.worstAllowed;
      if (miss.quadratic > 1) {
        d.split = edgesToSplit(p, miss.edges);
        t.resolved = false;
      }
    }
  }
  decisions_.push_back(d);
  const int index = static_cast<int>(decisions_.size()) - 1;
  decisionOf_.emplace(key, index);
  return index;
}

// The linear interpolant's misses at the edge midpoints and the check
// points, the quadratic's at the check points.
Misses ShadowFieldBuilder::estimate(const std::array<double, 6>& values, const TriangleKey& key,
                                    const std::array<Vec2d, 3>& p) const {
  Misses miss;
  for (int i = 0; i < 3; ++i) {
    const double a = values[static_cast<std::size_t>(i)];
    const double b = values[static_cast<std::size_t>((i + 1) % 3)];
    const double mid = values[static_cast<std::size_t>(i) + 3];
    miss.edges[static_cast<std::size_t>(i)] = std::abs(mid - 0.5 * (a + b)) / allowed(mid);
    miss.linear = std::max(miss.linear, miss.edges[static_cast<std::size_t>(i)]);
  }
  const std::array<double, 6>& checks = checkValues_.at(key);
  for (int i = 0; i < checkCount(p); ++i) {
    const std::array<double, 3>& l = kChecks[static_cast<std::size_t>(i)];
    const double exact = checks[static_cast<std::size_t>(i)];
    const double lin = l[0] * values[0] + l[1] * values[1] + l[2] * values[2];
    miss.linear = std::max(miss.linear, std::abs(exact - lin) / allowed(exact));
    miss.quadratic = std::max(
        miss.quadratic, std::abs(exact - quadratic(values, l[0], l[1], l[2])) / allowed(exact));
    miss.worstAllowed = std::min(miss.worstAllowed, allowed(exact));
  }
  return miss;
}

// The edges whose midpoints miss, or the longest, but none shorter than
// minEdge_.
std::array<bool, 3> ShadowFieldBuilder::edgesToSplit(const std::array<Vec2d, 3>& p,
                                                     const std::array<double, 3>& edgeMiss) const {
  std::array<bool, 3> split{};
  int longest = 0;
  double longestLength = -1;
  for (int i = 0; i < 3; ++i) {
    const Vec2d& a = p[static_cast<std::size_t>(i)];
    const Vec2d& b = p[static_cast<std::size_t>((i + 1) % 3)];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len > longestLength) {
      longestLength = len;
      longest = i;
    }
    split[static_cast<std::size_t>(i)] =
        edgeMiss[static_cast<std::size_t>(i)] > 1 && len > minEdge_;
  }
  if (!split[0] && !split[1] && !split[2] && longestLength > minEdge_)
    split[static_cast<std::size_t>(longest)] = true;
  return split;
}

std::vector<Cdt::Face_handle> ShadowFieldBuilder::receiverTriangles() const {
  std::vector<Cdt::Face_handle> triangles;
  for (Cdt::Finite_faces_iterator f = cdt_.finite_faces_begin(); f != cdt_.finite_faces_end(); ++f)
    if (f->info().face >= 0) triangles.push_back(f);
  return triangles;
}

// Inserts the midpoints and labels the new triangles with their faces;
// returns the next round's triangles. Every triangle an insertion creates
// or flips is incident to the new vertex, so only those are unlabelled (-2,
// and without a decision); labelTriangles spreads their neighbours' labels
// into them (constraints bound the faces), instead of locating every face
// of the mesh again each round.
std::vector<Cdt::Face_handle> ShadowFieldBuilder::split(const Splits& splits) {
  std::vector<Point> midpoints;
  for (const auto& [edge, ends] : splits)
    midpoints.push_back(CGAL::midpoint(ends.first->point(), ends.second->point()));
  std::vector<Cdt::Vertex_handle> inserted;
  for (const Point& q : midpoints) {
    const Cdt::Vertex_handle v = cdt_.insert(q);
    v->info() = static_cast<int>(field_.points.size());
    field_.points.push_back(toVec(q));
    inserted.push_back(v);
    Cdt::Face_circulator f = cdt_.incident_faces(v);
    const Cdt::Face_circulator first = f;
    if (f != nullptr) {
      do {
        if (!cdt_.is_infinite(f)) f->info() = TriangleInfo{};
      } while (++f != first);
    }
  }
  impl_.labelTriangles(inserted);
  return trianglesAround(inserted);
}

// The triangles around the new vertices, once each (-3 marks one taken),
// in the order of insertion.
std::vector<Cdt::Face_handle> ShadowFieldBuilder::trianglesAround(
    std::span<const Cdt::Vertex_handle> inserted) {
  std::vector<Cdt::Face_handle> fresh;
  for (const Cdt::Vertex_handle& v : inserted) {
    Cdt::Face_circulator f = cdt_.incident_faces(v);
    const Cdt::Face_circulator first = f;
    if (f == nullptr) continue;
    do {
      if (cdt_.is_infinite(f) || f->info().face < 0 || f->info().decision != -1) continue;
      f->info().decision = -3;
      fresh.push_back(f);
    } while (++f != first);
  }
  for (const Cdt::Face_handle& f : fresh)
    f->info().decision = -1;
  return fresh;
}

// The field: every triangle of the final triangulation, in its node order.
void ShadowFieldBuilder::collectTriangles() {
  field_.triangles.clear();
  field_.unresolved = 0;
  for (Cdt::Finite_faces_iterator f = cdt_.finite_faces_begin(); f != cdt_.finite_faces_end();
       ++f) {
    if (f->info().face < 0) continue;
    const Decision& d = decisions_[static_cast<std::size_t>(f->info().decision)];
    const ShadowTriangle t = rotatedTo(d.triangle, f->vertex(0)->info());
    if (!t.resolved) ++field_.unresolved;
    field_.triangles.push_back(t);
  }
}

// Conformity: a linear triangle next to a quadratic one follows the chord
// along their common edge where the neighbour follows the parabola through
// the edge's midpoint value, so the field would jump along the edge by up
// to the tolerance (straight seams in renders). Such a triangle becomes
// quadratic: the common edges' midpoint values (its own check already
// compared them with the chord), the chord's midpoint on its other edges
// (linear neighbours keep meeting it). Edges on D0 lines keep their jump
// (their midpoints have one value per face).
void ShadowFieldBuilder::makeConforming() {
  std::set<std::pair<int, int>> quadraticEdges;
  for (const ShadowTriangle& t : field_.triangles)
    if (t.degree == 2)
      for (int i = 0; i < 3; ++i)
        quadraticEdges.insert(edgeKey(t.nodes[static_cast<std::size_t>(i)],
                                      t.nodes[static_cast<std::size_t>((i + 1) % 3)]));
  for (ShadowTriangle& t : field_.triangles) {
    if (t.degree != 1 || umbra_(t.face)) continue;
    std::array<bool, 3> shared{};
    for (int i = 0; i < 3; ++i) {
      const int a = t.nodes[static_cast<std::size_t>(i)];
      const int b = t.nodes[static_cast<std::size_t>((i + 1) % 3)];
      shared[static_cast<std::size_t>(i)] =
          quadraticEdges.count(edgeKey(a, b)) > 0 &&
          midpointValues_.count(std::make_tuple(std::min(a, b), std::max(a, b), -1)) > 0;
    }
    if (!shared[0] && !shared[1] && !shared[2]) continue;
    t.degree = 2;
    for (int i = 0; i < 3; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      const double chord = 0.5 * (t.values[k] + t.values[(k + 1) % 3]);
      if (shared[k]) {
        t.errorEstimate = std::max(t.errorEstimate, std::abs(t.values[k + 3] - chord));
      } else {
        t.values[k + 3] = chord;
      }
    }
  }
}

// Quadratic triangles' midpoint nodes become points of their own.
void ShadowFieldBuilder::addMidpointNodes() {
  for (ShadowTriangle& t : field_.triangles) {
    if (t.degree != 2) continue;
    for (int i = 0; i < 3; ++i) {
      const Vec2d& a =
          field_.points[static_cast<std::size_t>(t.nodes[static_cast<std::size_t>(i)])];
      const Vec2d& b =
          field_.points[static_cast<std::size_t>(t.nodes[static_cast<std::size_t>((i + 1) % 3)])];
      t.nodes[static_cast<std::size_t>(i) + 3] = static_cast<int>(field_.points.size());
      field_.points.push_back({0.5 * (a.x + b.x), 0.5 * (a.y + b.y)});
    }
  }
}

}  // namespace

ShadowField reconstructShadowField(DiscontinuityMesh& mesh, const ValueFunction& value,
                                   const UmbraFunction& umbra, const ShadowFieldOptions& options) {
  return ShadowFieldBuilder(mesh, value, umbra, options).build();
}

}  // namespace isolux
