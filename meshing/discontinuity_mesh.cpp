#include "meshing/discontinuity_mesh.h"

#include <CGAL/Arr_point_location_result.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <exception>
#include <map>
#include <optional>

#include <tbb/parallel_for.h>

#include "core/cancellation.h"
#include "core/error.h"
#include "core/parallel.h"
#include "meshing/discontinuity_mesh_impl.h"

namespace isolux {

namespace exact {
Point toPoint(const Vec2d& p) {
  return {p.x, p.y};
}
Vec2d toVec(const Point& p) {
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y())};
}
}  // namespace exact

using namespace exact;

const char* regionName(Region region) {
  switch (region) {
    case Region::kPenumbra:
      return "penumbra";
    case Region::kUmbra:
      return "umbra";
    case Region::kLit:
      break;
  }
  return "lit";
}

Region MeshFace::combined() const {
  bool allLit = true, allUmbra = true;
  for (Region r : regions) {
    allLit = allLit && r == Region::kLit;
    allUmbra = allUmbra && r == Region::kUmbra;
  }
  if (allLit) return Region::kLit;
  return allUmbra ? Region::kUmbra : Region::kPenumbra;
}

namespace {

Polygon polygonOf(const std::vector<Vec2d>& loop) {
  Polygon p;
  for (const Vec2d& v : loop)
    p.push_back(toPoint(v));
  return p;
}

// Coordinates are snapped to a grid of step 2^-36 of the receiver's size
// (about 1.5e-11 of it) before they become exact points. Coincident events
// (an EV and a VE trace of the same line, computed by different
// roundings) then share their endpoints exactly instead of bounding
// slivers 1e-16 wide.
struct Snap {
  double step = 1;
  Vec2d operator()(const Vec2d& p) const {
    return {std::round(p.x / step) * step, std::round(p.y / step) * step};
  }
};

Snap snapFor(const ReceiverPlane& receiver) {
  double size = 0;
  for (const Vec2d& p : receiver.outer)
    size = std::max({size, std::abs(p.x), std::abs(p.y)});
  return {std::ldexp(1.0, std::ilogb(std::max(size, 1e-300)) + 1 - 36)};
}

void addLoop(const std::vector<Vec2d>& loop, const Snap& snap, std::vector<Segment>& out) {
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Point a = toPoint(snap(loop[i])), b = toPoint(snap(loop[(i + 1) % loop.size()]));
    if (a != b) out.emplace_back(a, b);
  }
}

std::vector<Vec2d> snapped(const std::vector<Vec2d>& loop, const Snap& snap) {
  std::vector<Vec2d> out;
  for (const Vec2d& p : loop)
    out.push_back(snap(p));
  return out;
}

}  // namespace

bool DiscontinuityMesh::Impl::onReceiver(const Point& p) const {
  if (outer.bounded_side(p) != CGAL::ON_BOUNDED_SIDE) return false;
  for (const Polygon& hole : holes)
    if (hole.bounded_side(p) != CGAL::ON_UNBOUNDED_SIDE) return false;
  return true;
}

namespace {

// Spreads labels from the triangles in `queue` across unconstrained edges
// into unlabelled (-2) neighbours, breadth first.
void spreadLabels(const Cdt& cdt, std::deque<Cdt::Face_handle>& queue) {
  while (!queue.empty()) {
    const Cdt::Face_handle f = queue.front();
    queue.pop_front();
    for (int i = 0; i < 3; ++i) {
      const Cdt::Face_handle g = f->neighbor(i);
      if (cdt.is_infinite(g) || f->is_constrained(i) || g->info().face != -2) continue;
      g->info().face = f->info().face;
      queue.push_back(g);
    }
  }
}

}  // namespace

int DiscontinuityMesh::Impl::locateLabel(Cdt::Face_handle f) {
  const Point c =
      CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
  if (!onReceiver(c)) return -1;
  const auto result = location->locate(c);
  const Arrangement::Face_const_handle* face = boost::get<Arrangement::Face_const_handle>(&result);
  ISOLUX_CHECK(face != nullptr);  // a triangle's centroid is off every edge
  const Arrangement::Face_handle handle = arrangement.non_const_handle(*face);
  FaceData& data = handle->data();
  data.inside = true;
  if (data.index < 0) {
    data.index = static_cast<int>(faces.size());
    MeshFace mf;
    mf.interior = toVec(c);
    mf.regions.assign(static_cast<std::size_t>(emitters), Region::kLit);
    faces.push_back(mf);
    faceHandles.push_back(handle);
  }
  return data.index;
}

void DiscontinuityMesh::Impl::labelTriangles() {
  std::deque<Cdt::Face_handle> queue;
  // -2: not labelled yet; labels already set (>= -1) spread first.
  for (Cdt::Finite_faces_iterator f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->info().face != -2) queue.push_back(f);
  spreadLabels(cdt, queue);
  for (Cdt::Finite_faces_iterator f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().face != -2) continue;
    throwIfCancelled();  // each location walks the arrangement: seconds on a large receiver
    f->info().face = locateLabel(f);
    queue.push_back(f);
    spreadLabels(cdt, queue);
  }
}

void DiscontinuityMesh::Impl::labelTriangles(std::span<const Cdt::Vertex_handle> inserted) {
  // The unlabelled triangles, and their labelled neighbours as the seeds:
  // the labels that reach them are the ones a walk from every labelled
  // triangle would bring (constraints bound the faces).
  std::vector<Cdt::Face_handle> unlabelled;
  std::deque<Cdt::Face_handle> queue;
  for (const Cdt::Vertex_handle& v : inserted) {
    Cdt::Face_circulator f = cdt.incident_faces(v);
    const Cdt::Face_circulator first = f;
    if (f == nullptr) continue;
    do {
      if (cdt.is_infinite(f) || f->info().face != -2) continue;
      unlabelled.push_back(f);
      for (int i = 0; i < 3; ++i) {
        const Cdt::Face_handle g = f->neighbor(i);
        if (!cdt.is_infinite(g) && !f->is_constrained(i) && g->info().face != -2)
          queue.push_back(g);
      }
    } while (++f != first);
  }
  spreadLabels(cdt, queue);
  for (const Cdt::Face_handle& f : unlabelled) {
    if (f->info().face != -2) continue;
    f->info().face = locateLabel(f);
    queue.push_back(f);
    spreadLabels(cdt, queue);
  }
}

DiscontinuityMesh::DiscontinuityMesh(const ReceiverPlane& receiver,
                                     std::span<const DiscontinuitySegment> segments, int emitters)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.receiver = receiver;
  m.emitters = emitters;
  m.segments.assign(segments.begin(), segments.end());
  m.observer = std::make_unique<FaceDataObserver>(m.arrangement);
  const Snap snap = snapFor(receiver);
  m.outer = polygonOf(snapped(receiver.outer, snap));
  for (const std::vector<Vec2d>& hole : receiver.holes)
    m.holes.push_back(polygonOf(snapped(hole, snap)));

  // The receiver's boundary and every segment of positive length, in one
  // sweep (aggregated insertion).
  std::vector<Segment> all;
  addLoop(receiver.outer, snap, all);
  for (const std::vector<Vec2d>& hole : receiver.holes)
    addLoop(hole, snap, all);
  for (const DiscontinuitySegment& s : segments) {
    const Point a = toPoint(snap(s.a)), b = toPoint(snap(s.b));
    if (a == b) {
      ++m.counts.droppedSegments;
      continue;
    }
    all.emplace_back(a, b);
    ++m.counts.segments;
  }
  CGAL::insert(m.arrangement, all.begin(), all.end());
  throwIfCancelled();
  m.location = std::make_unique<PointLocation>(m.arrangement);
  throwIfCancelled();

  // The triangulation constrained by every edge of the arrangement.
  // Inserted all at once: the vertices spatially sorted first (CGAL's
  // range insertion), several times faster than edge by edge.
  {
    std::vector<Point> points;
    std::map<const void*, std::size_t> indexOf;
    for (auto v = m.arrangement.vertices_begin(); v != m.arrangement.vertices_end(); ++v) {
      indexOf[&*v] = points.size();
      points.push_back(v->point());
    }
    std::vector<std::pair<std::size_t, std::size_t>> edges;
    for (auto e = m.arrangement.edges_begin(); e != m.arrangement.edges_end(); ++e)
      edges.emplace_back(indexOf.at(&*e->source()), indexOf.at(&*e->target()));
    m.cdt.insert_constraints(points.begin(), points.end(), edges.begin(), edges.end());
  }
  throwIfCancelled();
  for (Cdt::Finite_faces_iterator f = m.cdt.finite_faces_begin(); f != m.cdt.finite_faces_end();
       ++f)
    f->info().face = -2;
  m.labelTriangles();

  // Areas, counts and the triangulation in doubles.
  int next = 0;
  for (Cdt::Finite_vertices_iterator v = m.cdt.finite_vertices_begin();
       v != m.cdt.finite_vertices_end(); ++v) {
    v->info() = next++;
    m.triangulation.points.push_back(toVec(v->point()));
  }
  // Each face's interior point: the centroid of its fattest triangle (the
  // largest inradius), so that a face with a thin appendix is not
  // classified at a point a rounding away from its boundary.
  std::vector<double> fattest(m.faces.size(), -1);
  for (Cdt::Finite_faces_iterator f = m.cdt.finite_faces_begin(); f != m.cdt.finite_faces_end();
       ++f) {
    if (f->info().face < 0) continue;
    const Vec2d a = toVec(f->vertex(0)->point()), b = toVec(f->vertex(1)->point()),
                c = toVec(f->vertex(2)->point());
    const double twiceArea = std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
    const double perimeter = std::hypot(b.x - a.x, b.y - a.y) + std::hypot(c.x - b.x, c.y - b.y) +
                             std::hypot(a.x - c.x, a.y - c.y);
    const double inradius = perimeter > 0 ? twiceArea / perimeter : 0;
    const std::size_t i = static_cast<std::size_t>(f->info().face);
    if (inradius > fattest[i]) {
      fattest[i] = inradius;
      m.faces[i].interior = toVec(
          CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()));
    }
  }
  for (Cdt::Finite_faces_iterator f = m.cdt.finite_faces_begin(); f != m.cdt.finite_faces_end();
       ++f) {
    if (f->info().face < 0) continue;
    m.triangulation.triangles.push_back(
        {f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
    m.triangulation.face.push_back(f->info().face);
    m.faces[static_cast<std::size_t>(f->info().face)].area += CGAL::to_double(
        CGAL::area(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()));
  }
  m.counts.vertices = m.arrangement.number_of_vertices();
  m.counts.edges = m.arrangement.number_of_edges();
  m.counts.faces = m.faces.size();
}

DiscontinuityMesh::~DiscontinuityMesh() = default;
DiscontinuityMesh::DiscontinuityMesh(DiscontinuityMesh&&) noexcept = default;
DiscontinuityMesh& DiscontinuityMesh::operator=(DiscontinuityMesh&&) noexcept = default;

bool DiscontinuityMesh::valid() const {
  return impl_->arrangement.is_valid();
}
MeshCounts DiscontinuityMesh::counts() const {
  return impl_->counts;
}
std::span<const MeshFace> DiscontinuityMesh::faces() const {
  return impl_->faces;
}
const DiscontinuityMesh::Triangulation& DiscontinuityMesh::triangulation() const {
  return impl_->triangulation;
}
const ReceiverPlane& DiscontinuityMesh::receiver() const {
  return impl_->receiver;
}

namespace {

Region regionOf(Visibility v) {
  return v == Visibility::kFull ? Region::kLit
                                : (v == Visibility::kNone ? Region::kUmbra : Region::kPenumbra);
}

}  // namespace

void DiscontinuityMesh::classify(
    const std::function<Visibility(int emitter, const Vec3d& point)>& visibility) {
  Impl& m = *impl_;
  classify(EmitterRegions(m.receiver, m.segments, m.emitters, visibility));
}

void DiscontinuityMesh::classify(const EmitterRegions& regions) {
  Impl& m = *impl_;
  ISOLUX_CHECK(regions.emitters() == m.emitters);
  // Emitter by emitter in parallel: each writes its own entry of every
  // face's regions, and each coarse mesh is queried by one thread only
  // (CGAL's lazy exact numbers are not safe to share); an exception is
  // rethrown for the lowest emitter that raised one.
  std::vector<std::exception_ptr> failures(static_cast<std::size_t>(std::max(m.emitters, 0)));
  parallelFor(0, m.emitters, [&](int e) {
    try {
      for (MeshFace& face : m.faces) {
        throwIfCancelled();
        face.regions[static_cast<std::size_t>(e)] = regions.at(e, face.interior);
      }
    } catch (...) {
      failures[static_cast<std::size_t>(e)] = std::current_exception();
    }
  });
  for (const std::exception_ptr& failure : failures)
    if (failure) std::rethrow_exception(failure);
  for (std::size_t i = 0; i < m.faces.size(); ++i) {
    FaceData& data = m.faceHandles[i]->data();
    data.regions = m.faces[i].regions;
    data.classified = true;
  }
}

EmitterRegions::EmitterRegions(
    const ReceiverPlane& receiver, std::span<const DiscontinuitySegment> segments, int emitters,
    std::function<Visibility(int emitter, const Vec3d& point)> visibility)
    : receiver_(receiver), visibility_(std::move(visibility)) {
  // Per emitter its extremal events and the D0 lines, in a mesh of their
  // own (an emitter without either: the receiver as one face).
  std::vector<std::optional<DiscontinuityMesh>> meshes(
      static_cast<std::size_t>(std::max(emitters, 0)));
  std::vector<std::exception_ptr> failures(meshes.size());
  parallelFor(0, emitters, [&](int e) {
    try {
      throwIfCancelled();
      std::vector<DiscontinuitySegment> extremal;
      for (const DiscontinuitySegment& s : segments)
        if (s.type == EventType::kD0 || (s.emitter == e && s.extremal)) extremal.push_back(s);
      DiscontinuityMesh& coarse =
          meshes[static_cast<std::size_t>(e)].emplace(receiver_, extremal, 1);
      coarse.classifyEachFace([&](int, const Vec3d& p) { return visibility_(e, p); });
    } catch (...) {
      failures[static_cast<std::size_t>(e)] = std::current_exception();
    }
  });
  for (const std::exception_ptr& failure : failures)
    if (failure) std::rethrow_exception(failure);
  for (std::optional<DiscontinuityMesh>& mesh : meshes)
    meshes_.push_back(std::move(*mesh));
}

EmitterRegions::~EmitterRegions() = default;
EmitterRegions::EmitterRegions(EmitterRegions&&) noexcept = default;
EmitterRegions& EmitterRegions::operator=(EmitterRegions&&) noexcept = default;

Region EmitterRegions::at(int emitter, const Vec2d& point) const {
  const DiscontinuityMesh& coarse = meshes_[static_cast<std::size_t>(emitter)];
  const int j = coarse.locate(point);
  return j >= 0 ? coarse.faces()[static_cast<std::size_t>(j)].regions[0]
                : regionOf(visibility_(emitter, receiver_.toWorld(point)));
}

void DiscontinuityMesh::classifyEachFace(
    const std::function<Visibility(int emitter, const Vec3d& point)>& visibility) {
  Impl& m = *impl_;
  for (std::size_t i = 0; i < m.faces.size(); ++i) {
    throwIfCancelled();  // each face's visibility is an exact backprojection
    MeshFace& face = m.faces[i];
    const Vec3d p = m.receiver.toWorld(face.interior);
    for (int e = 0; e < m.emitters; ++e)
      face.regions[static_cast<std::size_t>(e)] = regionOf(visibility(e, p));
    FaceData& data = m.faceHandles[i]->data();
    data.regions = face.regions;
    data.classified = true;
  }
}

int DiscontinuityMesh::locate(const Vec2d& point) const {
  const Impl& m = *impl_;
  const Point p = toPoint(point);
  if (m.outer.bounded_side(p) == CGAL::ON_UNBOUNDED_SIDE) return -1;
  for (const Polygon& hole : m.holes)
    if (hole.bounded_side(p) == CGAL::ON_BOUNDED_SIDE) return -1;
  const auto result = m.location->locate(p);
  if (const auto* face = boost::get<Arrangement::Face_const_handle>(&result))
    return (*face)->data().index;
  // On an edge or a vertex: a face beside it that is on the receiver.
  if (const auto* edge = boost::get<Arrangement::Halfedge_const_handle>(&result)) {
    const int a = (*edge)->face()->data().index;
    return a >= 0 ? a : (*edge)->twin()->face()->data().index;
  }
  if (const auto* vertex = boost::get<Arrangement::Vertex_const_handle>(&result)) {
    if ((*vertex)->is_isolated()) return (*vertex)->face()->data().index;
    auto around = (*vertex)->incident_halfedges();
    const auto first = around;
    do {
      if (around->face()->data().index >= 0) return around->face()->data().index;
    } while (++around != first);
  }
  return -1;
}

}  // namespace isolux
