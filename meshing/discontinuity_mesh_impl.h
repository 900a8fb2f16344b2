// Internal to meshing/: the CGAL types behind discontinuity_mesh.h, shared
// by the .cpp files that work on the exact arrangement and triangulation.
// Never include this header outside meshing/*.cpp.
#pragma once

#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_landmarks_point_location.h>
#include <CGAL/Arr_observer.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <memory>
#include <span>
#include <vector>

#include "meshing/discontinuity_mesh.h"

namespace isolux::exact {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_2;
using Segment = Kernel::Segment_2;
using Polygon = CGAL::Polygon_2<Kernel>;

// What a face of the arrangement knows.
struct FaceData {
  bool inside = false;      // on the receiver
  bool classified = false;  // regions are current
  int index = -1;           // into DiscontinuityMesh::faces(), inside faces only
  std::vector<Region> regions;
};

using Traits = CGAL::Arr_segment_traits_2<Kernel>;
using Dcel = CGAL::Arr_face_extended_dcel<Traits, FaceData>;
using Arrangement = CGAL::Arrangement_2<Traits, Dcel>;
using PointLocation = CGAL::Arr_landmarks_point_location<Arrangement>;

// Keeps face data current while segments are inserted: a split face hands
// its data to the new face, and both must be classified again.
class FaceDataObserver : public CGAL::Arr_observer<Arrangement> {
 public:
  explicit FaceDataObserver(Arrangement& arrangement)
      : CGAL::Arr_observer<Arrangement>(arrangement) {}
  void after_split_face(Face_handle face, Face_handle created, bool) override {
    created->set_data(face->data());
    face->data().classified = false;
    created->data().classified = false;
    created->data().index = -1;
  }
};

// What a triangle of the triangulation knows: the mesh face it lies in (-1
// outside the receiver, -2 not labelled yet) and, while the shadow field
// refines it, the index of its decision there (-1 none yet). An insertion
// resets both on every triangle it creates or flips, so a decision stays
// with a triangle exactly as long as its vertices do.
struct TriangleInfo {
  int face = -2;
  int decision = -1;
};

// The triangulation: vertex info = index into the points list.
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using ConstrainedFace = CGAL::Constrained_triangulation_face_base_2<Kernel>;
using FaceBase = CGAL::Triangulation_face_base_with_info_2<TriangleInfo, Kernel, ConstrainedFace>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;

Point toPoint(const Vec2d& p);
Vec2d toVec(const Point& p);

}  // namespace isolux::exact

namespace isolux {

struct DiscontinuityMesh::Impl {
  ReceiverPlane receiver;
  int emitters = 0;
  exact::Arrangement arrangement;
  std::unique_ptr<exact::FaceDataObserver> observer;
  std::unique_ptr<exact::PointLocation> location;
  exact::Polygon outer;
  std::vector<exact::Polygon> holes;
  exact::Cdt cdt;
  std::vector<MeshFace> faces;
  std::vector<exact::Arrangement::Face_handle> faceHandles;
  Triangulation triangulation;
  MeshCounts counts;
  std::vector<DiscontinuitySegment> segments;  // as given

  // Labels every finite triangle of `cdt` with its mesh face (face info),
  // spreading the labels of labelled triangles across unconstrained edges
  // and locating one triangle of each unlabelled component.
  void labelTriangles();
  // The same after inserting `inserted` into a labelled triangulation: the
  // unlabelled triangles are all incident to them (an insertion creates or
  // flips only triangles around the new vertex), so only those are visited.
  void labelTriangles(std::span<const exact::Cdt::Vertex_handle> inserted);
  bool onReceiver(const exact::Point& p) const;
  // The mesh face of a triangle found by locating its centroid (-1 off the
  // receiver); a face seen for the first time gets its index here.
  int locateLabel(exact::Cdt::Face_handle f);
};

}  // namespace isolux
