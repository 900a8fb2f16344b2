#include "meshing/discontinuities.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/polygon.h"

namespace isolux {

const char* eventName(EventType type) {
  switch (type) {
    case EventType::kVE:
      return "VE";
    case EventType::kD0:
      return "D0";
    case EventType::kEV:
      break;
  }
  return "EV";
}

ReceiverPlane ReceiverPlane::of(std::span<const Vec3d> outer,
                                std::span<const std::vector<Vec3d>> holes) {
  ReceiverPlane r;
  r.frame = polygonFrame(outer);
  r.outer = projectToFrame(outer, r.frame);
  for (const std::vector<Vec3d>& hole : holes)
    r.holes.push_back(projectToFrame(hole, r.frame));
  return r;
}

namespace {

// The rectangle segments are clipped to: the receiver's bounding rectangle
// enlarged by 1% of its diagonal on every side, so that segment ends never
// fall on the receiver's boundary by accident of rounding.
struct Window {
  double x0, x1, y0, y1;
};

Window windowOf(const ReceiverPlane& receiver) {
  Window w{1e300, -1e300, 1e300, -1e300};
  for (const Vec2d& p : receiver.outer) {
    w.x0 = std::min(w.x0, p.x);
    w.x1 = std::max(w.x1, p.x);
    w.y0 = std::min(w.y0, p.y);
    w.y1 = std::max(w.y1, p.y);
  }
  const double margin = 0.01 * std::hypot(w.x1 - w.x0, w.y1 - w.y0);
  return {w.x0 - margin, w.x1 + margin, w.y0 - margin, w.y1 + margin};
}

// Liang-Barsky: the part of p + t d, t in [t0, t1], inside the window.
bool clipToWindow(const Window& w, const Vec2d& p, const Vec2d& d, double t0, double t1, Vec2d& a,
                  Vec2d& b) {
  auto edge = [&](double q, double r) {  // q t <= r
    if (q == 0) return r >= 0;
    const double t = r / q;
    if (q < 0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    return t0 <= t1;
  };
  if (!edge(-d.x, p.x - w.x0) || !edge(d.x, w.x1 - p.x) || !edge(-d.y, p.y - w.y0) ||
      !edge(d.y, w.y1 - p.y))
    return false;
  a = {p.x + t0 * d.x, p.y + t0 * d.y};
  b = {p.x + t1 * d.x, p.y + t1 * d.y};
  return t1 > t0;
}

// The trace on the receiver's plane (height h = 0) of the central projection
// from `centre` of the segment q0 q1, over the part of the segment where
// the projection exists: below the centre (h in [0, h_c): EV, the occluder
// edge between the emitter vertex and the plane) or above it (h > h_c: VE,
// the emitter edge projected through the occluder vertex). `keep` (a plane,
// signed distance >= 0) restricts the segment further when given. Where the
// segment reaches the centre's height its projection goes to infinity: the
// trace is then a ray, clipped to the window like any segment.
std::optional<std::pair<Vec2d, Vec2d>> trace(const Frame& frame, const Window& window,
                                             const Vec3d& centre, const Vec3d& q0, const Vec3d& q1,
                                             bool below, const std::optional<Plane>& keep) {
  const Vec3d c = frame.toLocal(centre), a = frame.toLocal(q0), b = frame.toLocal(q1);
  const double hc = c.z;
  if (!(hc > 0)) return std::nullopt;
  // Parameter interval [s0, s1] of q(s) = a + s (b - a) where it is valid.
  double s0 = 0, s1 = 1;
  auto restrict = [&](double f0, double f1, bool strict) {  // keep f(s) >= 0 (> 0 if strict)
    if (f0 >= 0 && f1 >= 0) return !(strict && f0 == 0 && f1 == 0);
    if (f0 < 0 && f1 < 0) return false;
    const double s = f0 / (f0 - f1);
    if (f0 < 0) {
      s0 = std::max(s0, s);
    } else {
      s1 = std::min(s1, s);
    }
    return s0 < s1;
  };
  const double level = 1e-12 * hc;
  if (below) {
    if (!restrict(a.z, b.z, false)) return std::nullopt;
    if (!restrict(hc - a.z, hc - b.z, true)) return std::nullopt;
  } else {
    if (!restrict(a.z - hc, b.z - hc, true)) return std::nullopt;
  }
  if (keep) {
    if (!restrict(keep->signedDistance(q0), keep->signedDistance(q1), false)) return std::nullopt;
  }
  auto at = [&](double s) { return a + s * (b - a); };
  auto project = [&](const Vec3d& q) -> Vec2d {
    const double t = hc / (hc - q.z);
    return {c.x + t * (q.x - c.x), c.y + t * (q.y - c.y)};
  };
  const Vec3d p0 = at(s0), p1 = at(s1);
  const bool finite0 = std::abs(hc - p0.z) > level, finite1 = std::abs(hc - p1.z) > level;
  Vec2d from, to;
  if (finite0 && finite1) {
    const Vec2d x0 = project(p0), x1 = project(p1);
    if (!clipToWindow(window, x0, {x1.x - x0.x, x1.y - x0.y}, 0, 1, from, to)) return std::nullopt;
  } else if (finite0 || finite1) {
    const Vec2d x = project(finite0 ? p0 : p1);
    const Vec2d m = project(at(0.5 * (s0 + s1)));
    if (!clipToWindow(window, x, {m.x - x.x, m.y - x.y}, 0, 1e300, from, to)) return std::nullopt;
  } else {
    return std::nullopt;  // parallel to the plane at the centre's height: at infinity
  }
  return std::make_pair(from, to);
}

int sideOf(const Plane& plane, const Vec3d& p, double tol) {
  const double d = plane.signedDistance(p);
  return d > tol ? 1 : (d < -tol ? -1 : 0);
}

// True if every point lies on one side of the plane (or on it).
bool allOnOneSide(const Plane& plane, std::span<const Vec3d> points, double tol) {
  int seen = 0;
  for (const Vec3d& p : points) {
    const int s = sideOf(plane, p, tol);
    if (s == 0) continue;
    if (seen != 0 && s != seen) return false;
    seen = s;
  }
  return true;
}

std::optional<Plane> planeThrough(const Vec3d& p, const Vec3d& q, const Vec3d& r) {
  const Vec3d normal = cross(q - p, r - p);
  const double size = length(normal);
  if (!(size > 1e-300)) return std::nullopt;
  return Plane::throughPoint(normal / size, p);
}

// An occluder edge is a silhouette seen from v if the surface ends there or
// both polygons meeting at it lie strictly on one side of the wedge plane.
bool silhouetteFrom(const OccluderEdge& e, const Plane& wedge, double tol) {
  if (e.across.empty()) return true;
  const int own = sideOf(wedge, e.awayFromEdge, tol);
  if (own == 0) return false;
  for (const Vec3d& other : e.acrossAway)
    if (sideOf(wedge, other, tol) != own) return false;
  return true;
}

// The parts of a trace (from, to on the receiver's plane, receiver frame)
// that are real visual events: where the generating line - from the
// emitter's plane through the apex (the emitter vertex of an EV event, the
// occluder vertex of a VE event) to the trace point - meets no occluder
// other than those owning the event's feature (`excluded`). Where another
// occluder crosses that line, the feature's view of the emitter is hidden
// and nothing changes across the trace.
//
// All generating lines lie in the wedge plane W through the apex and the
// trace. Each candidate's (convex) parts are cut by W; the cut is kept in
// front of the emitter's plane and of the receiver's, and inside the cone
// of lines from the apex to the trace (both nappes for VE: the line passes
// the apex between the emitter and the receiver); its ends, projected from
// the apex onto the trace, bound the hidden parameter interval. Hidden
// intervals are shrunk by 1e-7 of the trace at each end (a trace is kept
// a little too long rather than too short: a short one could leave a
// face's boundary open), and cuts shorter than 1e-9 of the scale are
// ignored (an occluder touching the line blocks nothing).
std::vector<std::pair<Vec2d, Vec2d>> visibleParts(const Frame& frame, const Vec2d& from,
                                                  const Vec2d& to, const Vec3d& apex,
                                                  bool bothNappes, const Plane& emitterPlane,
                                                  const OccluderSet& occluders,
                                                  std::span<const int> candidates,
                                                  std::span<const int> excluded, double scale) {
  const Vec3d q0 = frame.toWorld({from.x, from.y, 0}), q1 = frame.toWorld({to.x, to.y, 0});
  const Vec3d axis1 = normalize(q0 - apex);
  Vec3d axis2 = (q1 - apex) - dot(q1 - apex, axis1) * axis1;
  const double width = length(axis2);
  if (!(width > 1e-12 * scale)) return {{from, to}};
  axis2 = axis2 / width;
  const Vec3d wn = cross(axis1, axis2);
  auto flat = [&](const Vec3d& p) { return Vec2d{dot(p - apex, axis1), dot(p - apex, axis2)}; };
  const Vec2d f0 = flat(q0), f1 = flat(q1), d{f1.x - f0.x, f1.y - f0.y};
  auto cross2 = [](const Vec2d& a, const Vec2d& b) { return a.x * b.y - a.y * b.x; };
  const double tol = 1e-9 * scale;
  Bounds region = Bounds::of(std::vector<Vec3d>{apex, q0, q1});
  if (bothNappes) {
    // The emitter side of the apex: the lines continue up to the emitter's plane.
    for (const Vec3d& q : {q0, q1}) {
      const double a = emitterPlane.signedDistance(apex), b = emitterPlane.signedDistance(q);
      if (a - b != 0) region.extend(apex + (a / (a - b)) * (q - apex));
    }
  }
  std::vector<std::pair<double, double>> hidden;
  auto cutBy = [&](std::span<const Vec3d> polygon) {
    // The polygon's crossing of W: the points where its boundary changes side.
    std::vector<Vec3d> ends;
    double near = 0;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Vec3d& a = polygon[i];
      const Vec3d& b = polygon[(i + 1) % polygon.size()];
      const double da = dot(a - apex, wn), db = dot(b - apex, wn);
      near = std::max(near, std::abs(da));
      if ((da > 0) != (db > 0)) ends.push_back(a + (da / (da - db)) * (b - a));
    }
    if (ends.size() != 2 || !(near > tol)) return;  // misses W, touches it, or lies in it
    Vec3d a = ends[0], b = ends[1];
    // In front of the emitter's plane and of the receiver's.
    auto keep = [&](double sa, double sb) {
      if (sa <= tol && sb <= tol) return false;
      if (sa < tol) a = a + ((tol - sa) / (sb - sa)) * (b - a);
      if (sb < tol) b = b + ((tol - sb) / (sa - sb)) * (a - b);
      return true;
    };
    if (!keep(emitterPlane.signedDistance(a), emitterPlane.signedDistance(b))) return;
    if (!keep(frame.toLocal(a).z, frame.toLocal(b).z)) return;
    // Inside the cone (or the double cone) of lines from the apex to the trace.
    const Vec2d fa = flat(a), fb = flat(b);
    const double sign = cross2(f0, f1) > 0 ? 1 : -1;
    std::vector<std::pair<double, double>> pieces;  // parameter along a -> b
    for (double nappe : {1.0, -1.0}) {
      if (nappe < 0 && !bothNappes) break;
      double t0 = 0, t1 = 1;
      for (const auto& [u, v] : {std::pair{f0, 1.0}, std::pair{f1, -1.0}}) {
        const double ga = sign * v * nappe * cross2(u, fa), gb = sign * v * nappe * cross2(u, fb);
        if (ga < 0 && gb < 0)
          t1 = -1;
        else if (ga < 0)
          t0 = std::max(t0, ga / (ga - gb));
        else if (gb < 0)
          t1 = std::min(t1, ga / (ga - gb));
      }
      if (t1 - t0 > 0) pieces.push_back({t0, t1});
    }
    for (const auto& [t0, t1] : pieces) {
      const Vec2d pa{fa.x + t0 * (fb.x - fa.x), fa.y + t0 * (fb.y - fa.y)};
      const Vec2d pb{fa.x + t1 * (fb.x - fa.x), fa.y + t1 * (fb.y - fa.y)};
      if (std::hypot(pb.x - pa.x, pb.y - pa.y) <= tol) continue;
      // Central projection from the apex onto the trace: cross(r, f0 + l d) = 0.
      auto lambda = [&](const Vec2d& r) { return -cross2(r, f0) / cross2(r, d); };
      double l0 = lambda(pa), l1 = lambda(pb);
      if (!std::isfinite(l0) || !std::isfinite(l1)) continue;
      if (l0 > l1) std::swap(l0, l1);
      l0 = std::max(l0, 0.0) + 1e-7;
      l1 = std::min(l1, 1.0) - 1e-7;
      if (l1 > l0) hidden.push_back({l0, l1});
    }
  };
  for (int k : candidates) {
    if (std::find(excluded.begin(), excluded.end(), k) != excluded.end()) continue;
    if (!occluders.bounds(k).overlaps(region)) continue;
    if (occluders.convex(k)) {
      cutBy(occluders.occluders()[static_cast<std::size_t>(k)].vertices);
      continue;
    }
    const auto [first, last] = occluders.piecesOf(k);
    for (int p = first; p < last; ++p) {
      const OccluderPiece& piece = occluders.pieces()[static_cast<std::size_t>(p)];
      if (piece.bounds.overlaps(region)) cutBy(piece.vertices);
    }
  }
  if (hidden.empty()) return {{from, to}};
  std::sort(hidden.begin(), hidden.end());
  std::vector<std::pair<Vec2d, Vec2d>> out;
  double start = 0;
  auto at = [&](double l) {
    return Vec2d{from.x + l * (to.x - from.x), from.y + l * (to.y - from.y)};
  };
  for (const auto& [h0, h1] : hidden) {
    if (h0 > start) out.push_back({at(start), at(h0)});
    start = std::max(start, h1);
  }
  if (start < 1) out.push_back({at(start), to});
  return out;
}

}  // namespace

std::vector<DiscontinuitySegment> discontinuitySegments(const ReceiverPlane& receiver,
                                                        const PolygonEmitter& emitter,
                                                        int emitterIndex,
                                                        const OccluderSet& occluders,
                                                        std::span<const int> candidates,
                                                        const DiscontinuityOptions& options) {
  std::vector<DiscontinuitySegment> out = contactSegments(receiver, occluders, candidates);
  for (DiscontinuitySegment& s : out)
    s.emitter = emitterIndex;
  const Window window = windowOf(receiver);
  const Frame& frame = receiver.frame;
  const std::vector<Vec3d>& ev = emitter.vertices;
  const Plane emitterPlane = Plane::throughPoint(emitter.normal, ev[0]);
  const double scale =
      polygonDiameter(ev) + std::hypot(window.x1 - window.x0, window.y1 - window.y0);
  const double tol = 1e-12 * scale;
  auto add = [&](const std::optional<std::pair<Vec2d, Vec2d>>& t, EventType type, bool extremal,
                 int occluder, const Vec3d& apex, std::span<const int> excluded) {
    if (!t) return;
    if (!extremal && !options.interiorEvents) return;
    if (!options.visibleOnly) {
      out.push_back({t->first, t->second, type, extremal, emitterIndex, occluder});
      return;
    }
    for (const auto& [a, b] : visibleParts(frame, t->first, t->second, apex, type == EventType::kVE,
                                           emitterPlane, occluders, candidates, excluded, scale))
      out.push_back({a, b, type, extremal, emitterIndex, occluder});
  };

  // EV: each emitter vertex with each silhouette edge of the candidates.
  for (const Vec3d& v : ev) {
    if (!(frame.toLocal(v).z > 0)) continue;  // on or behind the receiver's plane
    for (int k : candidates) {
      const auto [first, last] = occluders.edgesOf(k);
      for (int i = first; i < last; ++i) {
        const OccluderEdge& e = occluders.edges()[static_cast<std::size_t>(i)];
        const std::optional<Plane> wedge = planeThrough(v, e.a, e.b);
        if (!wedge || !silhouetteFrom(e, *wedge, tol)) continue;
        const bool extremal = allOnOneSide(*wedge, ev, tol);
        std::vector<int> owners = e.across;
        owners.push_back(k);
        add(trace(frame, window, v, e.a, e.b, true, emitterPlane), EventType::kEV, extremal, k, v,
            owners);
      }
    }
  }

  // VE: each outline vertex of the candidates with each emitter edge.
  for (int k : candidates) {
    const std::vector<Vec3d>& ov = occluders.occluders()[static_cast<std::size_t>(k)].vertices;
    for (const Vec3d& w : ov) {
      if (!(emitterPlane.signedDistance(w) > tol) || !(frame.toLocal(w).z > 0)) continue;
      const bool free = occluders.onFreeEdge(w);
      const std::vector<Vec3d> around = occluders.neighbours(w);
      std::vector<int> owners;  // the candidates with this vertex
      for (int other : candidates) {
        const std::vector<Vec3d>& vs =
            occluders.occluders()[static_cast<std::size_t>(other)].vertices;
        for (const Vec3d& u : vs)
          if (u.x == w.x && u.y == w.y && u.z == w.z) {
            owners.push_back(other);
            break;
          }
      }
      // The candidates' edges that end at w (each geometric edge once per
      // occluder that has it).
      std::vector<const OccluderEdge*> incident;
      if (!free)
        for (int other : owners) {
          const auto [first, last] = occluders.edgesOf(other);
          for (int j = first; j < last; ++j) {
            const OccluderEdge& e = occluders.edges()[static_cast<std::size_t>(j)];
            if (e.a == w || e.b == w) incident.push_back(&e);
          }
        }
      // Whether w is a corner of the outline seen from `from`: two
      // silhouette edges that meet there with different far ends.
      const auto cornerFrom = [&](const Vec3d& from) {
        const Vec3d* first = nullptr;
        for (const OccluderEdge* e : incident) {
          const std::optional<Plane> plane = planeThrough(from, e->a, e->b);
          if (!plane || !silhouetteFrom(*e, *plane, tol)) continue;
          const Vec3d& far = e->a == w ? e->b : e->a;
          if (!first) {
            first = &far;
          } else if (!(far == *first)) {
            return true;
          }
        }
        return false;
      };
      // Whether the line through w along d goes, one way or the other,
      // behind every polygon that has w (into a solid whose faces face
      // out, as a box's corner seen through it): then the emitter's edge
      // crossing w is hidden, no event.
      const auto entersSolid = [&](const Vec3d& d) {
        bool forward = true, backward = true;
        for (int other : owners) {
          const double along = dot(occluders.plane(other).normal, d);
          forward = forward && along < 0;
          backward = backward && along > 0;
        }
        return forward || backward;
      };
      for (std::size_t i = 0; i < ev.size(); ++i) {
        const Vec3d& e1 = ev[i];
        const Vec3d& e2 = ev[(i + 1) % ev.size()];
        const std::optional<Plane> wedge = planeThrough(e1, e2, w);
        if (!wedge) continue;
        const bool tangent = allOnOneSide(*wedge, around, tol);
        // A corner of an aperture (a door's in a thick wall): the wedge cuts
        // the solid at w, which is no tangency, but the window's outline
        // turns there, where two silhouette edges meet, and an emitter edge
        // seen past it bounds the light all the same (without it, the umbra
        // of the door's top and side together had no boundary there).
        const bool corner = !free && !tangent && (cornerFrom(e1) || cornerFrom(e2)) &&
                            !entersSolid(w - 0.5 * (e1 + e2));
        if (!free && !tangent && !corner) continue;
        const bool extremal = (tangent || corner) && allOnOneSide(*wedge, ev, tol);
        add(trace(frame, window, w, e1, e2, false, std::nullopt), EventType::kVE, extremal, k, w,
            owners);
      }
    }
  }
  return out;
}

std::vector<DiscontinuitySegment> contactSegments(const ReceiverPlane& receiver,
                                                  const OccluderSet& occluders,
                                                  std::span<const int> candidates) {
  std::vector<DiscontinuitySegment> out;
  const Window window = windowOf(receiver);
  const Frame& frame = receiver.frame;
  const double tol = 1e-9 * std::hypot(window.x1 - window.x0, window.y1 - window.y0);
  auto add = [&](const Vec3d& p, const Vec3d& q, int k) {
    const Vec2d a{p.x, p.y};
    Vec2d from, to;
    if (clipToWindow(window, a, {q.x - p.x, q.y - p.y}, 0, 1, from, to))
      out.push_back({from, to, EventType::kD0, true, -1, k});
  };
  for (int k : candidates) {
    const auto [first, last] = occluders.piecesOf(k);
    for (int p = first; p < last; ++p) {
      const OccluderPiece& piece = occluders.pieces()[static_cast<std::size_t>(p)];
      std::array<Vec3d, 3> l;
      std::array<int, 3> side;
      for (int i = 0; i < 3; ++i) {
        l[i] = frame.toLocal(piece.vertices[i]);
        side[i] = l[i].z > tol ? 1 : (l[i].z < -tol ? -1 : 0);
      }
      // Lying on the plane: seen edge-on from the receiver, it blocks nothing
      // there, and its outline is no discontinuity.
      if (side[0] == 0 && side[1] == 0 && side[2] == 0) continue;
      // Edges lying on the plane, and crossings of edges through it.
      std::vector<Vec3d> crossing;
      for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3;
        if (side[i] == 0) crossing.push_back(l[i]);
        if (side[i] * side[j] < 0) {
          const double t = l[i].z / (l[i].z - l[j].z);
          crossing.push_back(l[i] + t * (l[j] - l[i]));
        }
      }
      if (crossing.size() >= 2) add(crossing[0], crossing[1], k);
    }
  }
  return out;
}

}  // namespace isolux
