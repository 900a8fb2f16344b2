// The structured reconstruction of a face whose frame runs at an angle to
// the emitter's plane (found against the Cornell box's path-traced
// reference: `left_wall #1`, 1 cm under the light's plane, 49% off while
// the field claimed the tolerance). The red wall's lower-right triangle
// has its top edge in the light's plane, where E falls to 0; its longest
// edge, which sets the face frame (faceFrame), is the diagonal, so the
// tensor cells run at about 45 degrees to that edge. The oracle is the
// exact kernel (sampling/irradiance.h).
//
// The control (the wall as a rectangle, frame along the plane) passes;
// the triangle with its longest-edge frame was 45% too high at z = 0.298 m;
// with the frame along the emitter plane's trace (reconstructFace's
// `direction`, which solveDirect sets: solver/direct.cpp kinkDirection) it
// is within the tolerance.
#include <gtest/gtest.h>

#include <cmath>

#include "core/polygon.h"
#include "sampling/face_reconstruction.h"
#include "sampling/irradiance.h"

namespace isolux {
namespace {

const std::vector<Emitter> kCornellLight = {PolygonEmitter::fromVertices({{0.343, 0.5488, 0.227},
                                                                          {0.343, 0.5488, 0.332},
                                                                          {0.213, 0.5488, 0.332},
                                                                          {0.213, 0.5488, 0.227}},
                                                                         1)};

// The largest relative error of the reconstruction of `polygon` at points
// 1 and 2 cm under the light's plane, at z = 0.2, 0.298 and 0.4 m (on the
// polygon's plane: x from it).
double worstNearThePlane(const std::vector<Vec3d>& polygon, const Vec3d* direction = nullptr) {
  LineOptions options;
  options.tolerance = 0.05;
  const FaceReconstruction field =
      reconstructFace(kCornellLight, polygon, options, FaceLines::kMidlines, direction);
  const Vec3d n = normalize(newellNormal(polygon));
  double worst = 0;
  for (double below : {0.0104, 0.02})
    for (double z : {0.2, 0.298, 0.4}) {
      const double y = 0.5488 - below;
      // The point of the polygon's plane at (y, z).
      const double x = polygon[0].x - (n.y * (y - polygon[0].y) + n.z * (z - polygon[0].z)) / n.x;
      const Vec3d p{x, y, z};
      const double exact = irradiance(kCornellLight, p, n);
      worst = std::max(worst, std::abs(field.at(p) - exact) / exact);
    }
  return worst;
}

TEST(FaceFrameAlignment, RectangleAlongTheEmittersPlane) {
  // Measured: 2.7% at worst.
  EXPECT_LT(worstNearThePlane(
                {{0.556, 0, 0}, {0.556, 0, 0.5592}, {0.556, 0.5488, 0.5592}, {0.556, 0.5488, 0}}),
            0.1);
}

TEST(FaceFrameAlignment, TriangleAtAnAngleToTheEmittersPlane) {
  const std::vector<Vec3d> triangle = {{0.5528, 0, 0}, {0.556, 0.5488, 0.5592}, {0.556, 0.5488, 0}};
  // The longest edge's frame (the diagonal): the grid at 45 degrees to the
  // kink missed it (45%) until cells were halved to their certified
  // bounds, which hold across the kink too.
  EXPECT_LT(worstNearThePlane(triangle), 0.05);
  // Along the light plane's trace on the wall.
  const Vec3d trace = cross(normalize(newellNormal(triangle)), Vec3d{0, -1, 0});
  EXPECT_LT(worstNearThePlane(triangle, &trace), 0.05);
}

}  // namespace
}  // namespace isolux
