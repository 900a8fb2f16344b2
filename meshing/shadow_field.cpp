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

// What was decided about one triangle (kept while it survives refinement).
struct Decision {
  ShadowTriangle triangle;
  std::array<bool, 3> split{};  // edges 01, 12, 20 to split
};

}  // namespace

ShadowField reconstructShadowField(DiscontinuityMesh& mesh,
                                   const std::function<double(int face, const Vec2d& point)>& value,
                                   const std::function<bool(int face)>& umbra,
                                   const ShadowFieldOptions& options) {
  DiscontinuityMesh::Impl& m = mesh.implementation();
  Cdt& cdt = m.cdt;
  ShadowField field;
  field.points = m.triangulation.points;
  double diameter = 0;
  for (const Vec2d& a : m.receiver.outer)
    for (const Vec2d& b : m.receiver.outer)
      diameter = std::max(diameter, std::hypot(a.x - b.x, a.y - b.y));
  const double minEdge = options.minEdge * diameter;
  double emax = options.referenceMax;

  // Values by (vertex, face) and by (edge, face): a vertex on a D0 line has
  // one value per side.
  std::unordered_map<std::pair<int, int>, double, IdsHash> vertexValues;
  std::unordered_map<std::tuple<int, int, int>, double, IdsHash> midpointValues;
  // Decisions by triangle (its sorted vertices and face): each triangle of
  // the triangulation also keeps its decision's index (TriangleInfo), so a
  // round looks up only the triangles the last insertions made.
  std::vector<Decision> decisions;
  std::unordered_map<std::tuple<int, int, int, int>, int, IdsHash> decisionOf;
  auto evaluate = [&](int face, const Vec2d& p) {
    ++field.evaluations;
    const double v = value(face, p);
    emax = std::max(emax, std::abs(v));
    return v;
  };
  // Only across a D0 line (an occluder standing on the receiver) does the
  // function jump. A point closer to one than 1e-8 of the receiver's
  // diameter is moved off it, perpendicularly, to that distance on the
  // side of the triangle's centroid (or, for a triangle too thin to tell,
  // of the face's interior point), and off every other D0 line near it (a
  // box's corner): 100x the edge-on tolerance of backprojection, so that
  // the standing occluder is seen on the right side even from a sliver
  // triangle along it; far below any tolerance of the field. A node on a D0
  // line has one value per face (each side's limit); elsewhere a node has
  // one value, whichever face asks first (the faces' values agree there,
  // up to the structured reconstruction's error where a lit face meets
  // another).
  const double nudge = 1e-8 * diameter;
  const double onLine = 1e-9 * diameter;
  std::vector<SegmentGrid::Segment> contactList;
  for (const DiscontinuitySegment& segment : m.segments)
    if (segment.type == EventType::kD0 &&
        (segment.a.x != segment.b.x || segment.a.y != segment.b.y))
      contactList.push_back({segment.a, segment.b});
  // Only the D0 segments near a point matter (within `nudge`; a point moved
  // off several stays within a few nudges of where it was), so they are
  // looked up in a grid, with room to spare: the same segments in the same
  // order decide as when all were scanned.
  const SegmentGrid contacts(std::move(contactList), 64 * nudge);
  // (Indices and plain references rather than a transform view and
  // structured bindings: clang 14, which builds the fuzzers, accepts
  // neither over libstdc++ 12's ranges nor in nested lambdas.)
  auto segment = [&](int k) -> const SegmentGrid::Segment& {
    return contacts.segments()[static_cast<std::size_t>(k)];
  };
  // The distance from p to the nearest D0 segment (or more than `nudge`).
  auto contactDistance = [&](const Vec2d& p) {
    double best = 1e300;
    for (const int k : contacts.near(p)) {
      const Vec2d &a = segment(k).first, &b = segment(k).second;
      const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
      const double t = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0);
      best = std::min(best, std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy));
    }
    return best;
  };
  // p moved off the D0 lines near it, towards `centroid`'s side.
  auto offContacts = [&](Vec2d p, const Vec2d& centroid, int face) {
    for (const int k : contacts.near(p)) {
      const Vec2d &a = segment(k).first, &b = segment(k).second;
      const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
      const double t = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0);
      if (!(std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy) < nudge)) continue;
      const double l = std::sqrt(l2);
      Vec2d normal{-dy / l, dx / l};
      auto side = [&](const Vec2d& q) { return normal.x * (q.x - a.x) + normal.y * (q.y - a.y); };
      double reference = side(centroid);
      if (std::abs(reference) <= nudge) {
        reference = side(mesh.faces()[static_cast<std::size_t>(face)].interior);
      }
      if (reference < 0) normal = {-normal.x, -normal.y};
      const double distance = normal.x * (p.x - a.x) + normal.y * (p.y - a.y);
      if (distance < nudge)
        p = {p.x + (nudge - distance) * normal.x, p.y + (nudge - distance) * normal.y};
    }
    return p;
  };
  // A node moves towards the triangle's centroid by as much (half the way in
  // a smaller triangle), then off the D0 lines.
  auto inward = [&](const Vec2d& p, const Vec2d& centroid, int face) {
    const double dx = centroid.x - p.x, dy = centroid.y - p.y;
    const double distance = std::hypot(dx, dy);
    Vec2d q = p;
    if (distance > 0) {
      const double step = std::min(nudge, 0.5 * distance) / distance;
      q = {p.x + step * dx, p.y + step * dy};
    }
    return contacts.empty() ? q : offContacts(q, centroid, face);
  };
  // A vertex's point and an edge's midpoint in doubles, from the points
  // list (converting the exact points again would cost more than the
  // arithmetic; the exact midpoint is only needed where it is inserted).
  auto pointOf = [&](Cdt::Vertex_handle v) -> const Vec2d& {
    return field.points[static_cast<std::size_t>(v->info())];
  };
  auto midpointOf = [&](Cdt::Vertex_handle a, Cdt::Vertex_handle b) {
    const Vec2d& p = pointOf(a);
    const Vec2d& q = pointOf(b);
    return Vec2d{0.5 * (p.x + q.x), 0.5 * (p.y + q.y)};
  };
  std::vector<signed char> vertexOnContact;  // per point: -1 unknown, 0, 1
  auto sideOf = [&](Cdt::Vertex_handle v, int face) {
    const std::size_t id = static_cast<std::size_t>(v->info());
    if (vertexOnContact.size() <= id) vertexOnContact.resize(id + 1, -1);
    if (vertexOnContact[id] < 0)
      vertexOnContact[id] = contactDistance(pointOf(v)) <= onLine ? 1 : 0;
    return vertexOnContact[id] ? face : -1;
  };
  auto atVertex = [&](Cdt::Vertex_handle v, int face, const Vec2d& centroid) {
    const auto key = std::make_pair(v->info(), sideOf(v, face));
    const auto it = vertexValues.find(key);
    if (it != vertexValues.end()) return it->second;
    return vertexValues[key] = evaluate(face, inward(pointOf(v), centroid, face));
  };
  auto atMidpoint = [&](Cdt::Vertex_handle a, Cdt::Vertex_handle b, int face,
                        const Vec2d& centroid) {
    const Vec2d p = midpointOf(a, b);
    const auto key = std::make_tuple(std::min(a->info(), b->info()), std::max(a->info(), b->info()),
                                     contactDistance(p) <= onLine ? face : -1);
    const auto it = midpointValues.find(key);
    if (it != midpointValues.end()) return it->second;
    return midpointValues[key] = evaluate(face, inward(p, centroid, face));
  };
  auto allowed = [&](double v) {
    return options.tolerance * std::max(std::abs(v), options.floor * emax);
  };
  // The check points of a triangle (barycentric): (2/3, 1/6, 1/6) and its
  // permutations; in a large triangle (longest edge above largeEdge of the
  // diameter) also (0.9, 0.05, 0.05) and its permutations, near the
  // corners, where a quadratic through the nodes can miss a feature that
  // the middle checks do not see (a 1.4 m penumbra triangle beside a box's
  // corner was 20% off 4 cm from its vertex, checked within 4%). Moved off
  // the D0 lines.
  static constexpr std::array<std::array<double, 3>, 6> kChecks = {{{2.0 / 3, 1.0 / 6, 1.0 / 6},
                                                                    {1.0 / 6, 2.0 / 3, 1.0 / 6},
                                                                    {1.0 / 6, 1.0 / 6, 2.0 / 3},
                                                                    {0.9, 0.05, 0.05},
                                                                    {0.05, 0.9, 0.05},
                                                                    {0.05, 0.05, 0.9}}};
  const double largeEdge = options.largeEdge * diameter;
  auto checkCount = [&](const std::array<Vec2d, 3>& p) {
    double longest = 0;
    for (int i = 0; i < 3; ++i) {
      const Vec2d& a = p[static_cast<std::size_t>(i)];
      const Vec2d& b = p[static_cast<std::size_t>((i + 1) % 3)];
      longest = std::max(longest, std::hypot(b.x - a.x, b.y - a.y));
    }
    return longest > largeEdge ? 6 : 3;
  };
  auto checkAt = [&](const std::array<Vec2d, 3>& p, int i) {
    const std::array<double, 3>& l = kChecks[static_cast<std::size_t>(i)];
    return Vec2d{l[0] * p[0].x + l[1] * p[1].x + l[2] * p[2].x,
                 l[0] * p[0].y + l[1] * p[1].y + l[2] * p[2].y};
  };
  using TriangleKey = std::tuple<int, int, int, int>;
  std::unordered_map<TriangleKey, std::array<double, 6>, IdsHash> checkValues;

  // Each round's new values are evaluated in parallel before the
  // triangles are decided (the decisions only read them): the points are
  // found in the triangulation's order, the first triangle to ask for a
  // node deciding where it is evaluated (as the decisions would), so the
  // result does not depend on the threads.
  // A request's point is moved off the D0 lines (and a node towards its
  // triangle's centroid) in the parallel part too: those moves only read
  // the grid of D0 lines.
  struct Request {
    int face;
    Vec2d point;     // the node or check point as found
    Vec2d centroid;  // of the triangle that asked
    bool node;       // a vertex or midpoint (moved inward), or a check point
    double* slot;    // where the value goes (a map entry, stable)
  };
  auto evaluateRound = [&](std::span<const Cdt::Face_handle> fresh) {
    std::vector<Request> requests;
    for (const Cdt::Face_handle& f : fresh) {
      const int face = f->info().face;
      if (face < 0 || f->info().decision >= 0) continue;
      const std::array<Cdt::Vertex_handle, 3> v = {f->vertex(0), f->vertex(1), f->vertex(2)};
      std::array<int, 3> sorted = {v[0]->info(), v[1]->info(), v[2]->info()};
      std::sort(sorted.begin(), sorted.end());
      const TriangleKey key = std::make_tuple(sorted[0], sorted[1], sorted[2], face);
      if (const auto known = decisionOf.find(key); known != decisionOf.end()) {
        f->info().decision = known->second;  // the same triangle made again
        continue;
      }
      if (umbra(face)) continue;
      const std::array<Vec2d, 3> p = {pointOf(v[0]), pointOf(v[1]), pointOf(v[2])};
      const Vec2d centroid{(p[0].x + p[1].x + p[2].x) / 3, (p[0].y + p[1].y + p[2].y) / 3};
      for (int i = 0; i < 3; ++i) {
        const Cdt::Vertex_handle a = v[static_cast<std::size_t>(i)];
        const Cdt::Vertex_handle b = v[static_cast<std::size_t>((i + 1) % 3)];
        const auto vkey = std::make_pair(a->info(), sideOf(a, face));
        if (!vertexValues.count(vkey)) {
          double& slot = vertexValues[vkey];
          requests.push_back({face, pointOf(a), centroid, true, &slot});
        }
        const Vec2d mid = midpointOf(a, b);
        const auto mkey =
            std::make_tuple(std::min(a->info(), b->info()), std::max(a->info(), b->info()),
                            contactDistance(mid) <= onLine ? face : -1);
        if (!midpointValues.count(mkey)) {
          double& slot = midpointValues[mkey];
          requests.push_back({face, mid, centroid, true, &slot});
        }
      }
      if (!checkValues.count(key)) {
        std::array<double, 6>& slots = checkValues[key];
        const int count = checkCount(p);
        for (int i = 0; i < count; ++i)
          requests.push_back(
              {face, checkAt(p, i), centroid, false, &slots[static_cast<std::size_t>(i)]});
      }
    }
    parallelFor(tbb::blocked_range<std::size_t>(0, requests.size(), 16),
                [&](const tbb::blocked_range<std::size_t>& range) {
                  throwIfCancelled();  // a large receiver's rounds take seconds
                  for (std::size_t k = range.begin(); k != range.end(); ++k) {
                    const Request& r = requests[k];
                    const Vec2d q = r.node             ? inward(r.point, r.centroid, r.face)
                                    : contacts.empty() ? r.point
                                                       : offContacts(r.point, r.centroid, r.face);
                    *r.slot = value(r.face, q);
                  }
                });
    field.evaluations += requests.size();
    for (const Request& r : requests)
      emax = std::max(emax, std::abs(*r.slot));
  };

  // A new triangle's decision: its values (found by this round's
  // evaluateRound), degree, error estimate and the edges to split; stored,
  // and its index returned.
  auto decide = [&](Cdt::Face_handle f, int face, const std::array<int, 3>& ids,
                    const TriangleKey& key) {
    const std::array<Cdt::Vertex_handle, 3> v = {f->vertex(0), f->vertex(1), f->vertex(2)};
    Decision d;
    ShadowTriangle& t = d.triangle;
    t.face = face;
    t.nodes = {ids[0], ids[1], ids[2], -1, -1, -1};
    if (!umbra(face)) {
      const std::array<Vec2d, 3> p = {pointOf(v[0]), pointOf(v[1]), pointOf(v[2])};
      const Vec2d centroid{(p[0].x + p[1].x + p[2].x) / 3, (p[0].y + p[1].y + p[2].y) / 3};
      for (int i = 0; i < 3; ++i) {
        t.values[static_cast<std::size_t>(i)] =
            atVertex(v[static_cast<std::size_t>(i)], face, centroid);
        t.values[static_cast<std::size_t>(i) + 3] =
            atMidpoint(v[static_cast<std::size_t>(i)], v[static_cast<std::size_t>((i + 1) % 3)],
                       face, centroid);
      }
      // Check points inside: (2/3, 1/6, 1/6) and its permutations.
      double linearMiss = 0, quadraticMiss = 0, worstAllowed = 1e300;
      std::array<double, 3> edgeMiss{};
      for (int i = 0; i < 3; ++i) {
        const double a = t.values[static_cast<std::size_t>(i)];
        const double b = t.values[static_cast<std::size_t>((i + 1) % 3)];
        const double mid = t.values[static_cast<std::size_t>(i) + 3];
        edgeMiss[static_cast<std::size_t>(i)] = std::abs(mid - 0.5 * (a + b)) / allowed(mid);
        linearMiss = std::max(linearMiss, edgeMiss[static_cast<std::size_t>(i)]);
      }
      const std::array<double, 6>& checks = checkValues.at(key);
      for (int i = 0; i < checkCount(p); ++i) {
        const std::array<double, 3>& l = kChecks[static_cast<std::size_t>(i)];
        const double exact = checks[static_cast<std::size_t>(i)];
        const double lin = l[0] * t.values[0] + l[1] * t.values[1] + l[2] * t.values[2];
        linearMiss = std::max(linearMiss, std::abs(exact - lin) / allowed(exact));
        quadraticMiss =
            std::max(quadraticMiss,
                     std::abs(exact - quadratic(t.values, l[0], l[1], l[2])) / allowed(exact));
        worstAllowed = std::min(worstAllowed, allowed(exact));
      }
      if (linearMiss <= 1) {
        t.degree = 1;
        t.errorEstimate = linearMiss * worstAllowed;
      } else {
        t.degree = 2;
        t.errorEstimate = quadraticMiss * worstAllowed;
        if (quadraticMiss > 1) {
          // Split the edges whose midpoints miss, or the longest.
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
            d.split[static_cast<std::size_t>(i)] =
                edgeMiss[static_cast<std::size_t>(i)] > 1 && len > minEdge;
          }
          if (!d.split[0] && !d.split[1] && !d.split[2] && longestLength > minEdge)
            d.split[static_cast<std::size_t>(longest)] = true;
          t.resolved = false;
        }
      }
    }
    decisions.push_back(d);
    const int index = static_cast<int>(decisions.size()) - 1;
    decisionOf.emplace(key, index);
    return index;
  };

  // The triangles decided this round: at first all, then only those the
  // last round's insertions made (a triangle with an edge to split never
  // survives the round: the midpoint lands on that edge, or the edge was
  // flipped by an earlier insertion, which remade the triangle too).
  std::vector<Cdt::Face_handle> fresh;
  for (Cdt::Finite_faces_iterator f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->info().face >= 0) fresh.push_back(f);
  for (field.rounds = 1;; ++field.rounds) {
    evaluateRound(fresh);
    std::map<std::pair<int, int>, std::pair<Cdt::Vertex_handle, Cdt::Vertex_handle>> splits;
    for (const Cdt::Face_handle& f : fresh) {
      const int face = f->info().face;
      const std::array<Cdt::Vertex_handle, 3> v = {f->vertex(0), f->vertex(1), f->vertex(2)};
      const std::array<int, 3> ids = {v[0]->info(), v[1]->info(), v[2]->info()};
      if (f->info().decision < 0) {
        std::array<int, 3> sorted = ids;
        std::sort(sorted.begin(), sorted.end());
        const auto key = std::make_tuple(sorted[0], sorted[1], sorted[2], face);
        if (const auto known = decisionOf.find(key); known != decisionOf.end())
          f->info().decision = known->second;
        else
          f->info().decision = decide(f, face, ids, key);
      }
      const Decision& d = decisions[static_cast<std::size_t>(f->info().decision)];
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
    if (splits.empty() || field.rounds >= options.maxRounds ||
        cdt.number_of_vertices() + splits.size() > options.maxVertices)
      break;

    // Insert the midpoints and label the new triangles with their faces.
    // Every triangle an insertion creates or flips is incident to the new
    // vertex, so only those are unlabelled (-2, and without a decision);
    // labelTriangles spreads their neighbours' labels into them
    // (constraints bound the faces), instead of locating every face of the
    // mesh again each round.
    std::vector<Point> midpoints;
    for (const auto& [k, ends] : splits)
      midpoints.push_back(CGAL::midpoint(ends.first->point(), ends.second->point()));
    std::vector<Cdt::Vertex_handle> inserted;
    for (const Point& q : midpoints) {
      const Cdt::Vertex_handle v = cdt.insert(q);
      v->info() = static_cast<int>(field.points.size());
      field.points.push_back(toVec(q));
      inserted.push_back(v);
      Cdt::Face_circulator f = cdt.incident_faces(v);
      const Cdt::Face_circulator first = f;
      if (f != nullptr) {
        do {
          if (!cdt.is_infinite(f)) f->info() = TriangleInfo{};
        } while (++f != first);
      }
    }
    m.labelTriangles(inserted);
    // The next round's triangles: those around the new vertices, once each
    // (-3 marks one taken), in the order of insertion.
    fresh.clear();
    for (const Cdt::Vertex_handle& v : inserted) {
      Cdt::Face_circulator f = cdt.incident_faces(v);
      const Cdt::Face_circulator first = f;
      if (f == nullptr) continue;
      do {
        if (cdt.is_infinite(f) || f->info().face < 0 || f->info().decision != -1) continue;
        f->info().decision = -3;
        fresh.push_back(f);
      } while (++f != first);
    }
    for (const Cdt::Face_handle& f : fresh)
      f->info().decision = -1;
  }

  // The field: every triangle of the final triangulation, in its node order
  // (the decision may have been made with the same vertices in another
  // rotation).
  field.triangles.clear();
  field.unresolved = 0;
  for (Cdt::Finite_faces_iterator f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().face < 0) continue;
    const std::array<int, 3> ids = {f->vertex(0)->info(), f->vertex(1)->info(),
                                    f->vertex(2)->info()};
    const Decision& d = decisions[static_cast<std::size_t>(f->info().decision)];
    ShadowTriangle t = d.triangle;
    const std::array<int, 3> stored = {t.nodes[0], t.nodes[1], t.nodes[2]};
    int shift = 0;
    while (stored[static_cast<std::size_t>(shift)] != ids[0])
      ++shift;
    if (shift != 0) {
      ShadowTriangle r = t;
      for (int i = 0; i < 3; ++i) {
        r.nodes[static_cast<std::size_t>(i)] = stored[static_cast<std::size_t>((i + shift) % 3)];
        r.values[static_cast<std::size_t>(i)] = t.values[static_cast<std::size_t>((i + shift) % 3)];
        r.values[static_cast<std::size_t>(i) + 3] =
            t.values[static_cast<std::size_t>((i + shift) % 3) + 3];
      }
      t = r;
    }
    if (!t.resolved) ++field.unresolved;
    field.triangles.push_back(t);
  }

  // Conformity: a linear triangle next to a quadratic one follows the chord
  // along their common edge where the neighbour follows the parabola
  // through the edge's midpoint value, so the field would jump along the
  // edge by up to the tolerance (straight seams in renders). Such a
  // triangle becomes quadratic: the common edges' midpoint values (its own
  // check already compared them with the chord), the chord's midpoint on
  // its other edges (linear neighbours keep meeting it). Edges on D0 lines
  // keep their jump (their midpoints have one value per face).
  auto edgeKey = [](int a, int b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
  std::set<std::pair<int, int>> quadraticEdges;
  for (const ShadowTriangle& t : field.triangles)
    if (t.degree == 2)
      for (int i = 0; i < 3; ++i)
        quadraticEdges.insert(edgeKey(t.nodes[static_cast<std::size_t>(i)],
                                      t.nodes[static_cast<std::size_t>((i + 1) % 3)]));
  for (ShadowTriangle& t : field.triangles) {
    if (t.degree != 1 || umbra(t.face)) continue;
    std::array<bool, 3> shared{};
    for (int i = 0; i < 3; ++i) {
      const int a = t.nodes[static_cast<std::size_t>(i)];
      const int b = t.nodes[static_cast<std::size_t>((i + 1) % 3)];
      shared[static_cast<std::size_t>(i)] =
          quadraticEdges.count(edgeKey(a, b)) > 0 &&
          midpointValues.count(std::make_tuple(std::min(a, b), std::max(a, b), -1)) > 0;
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

  // Quadratic triangles' midpoint nodes become points of their own.
  for (ShadowTriangle& t : field.triangles) {
    if (t.degree != 2) continue;
    for (int i = 0; i < 3; ++i) {
      const Vec2d& a = field.points[static_cast<std::size_t>(t.nodes[static_cast<std::size_t>(i)])];
      const Vec2d& b =
          field.points[static_cast<std::size_t>(t.nodes[static_cast<std::size_t>((i + 1) % 3)])];
      t.nodes[static_cast<std::size_t>(i) + 3] = static_cast<int>(field.points.size());
      field.points.push_back({0.5 * (a.x + b.x), 0.5 * (a.y + b.y)});
    }
  }
  field.maxValue = emax;
  return field;
}

}  // namespace isolux
