// Whole surfaces hidden from a shot by one separating wall
// (solver/shot_occluders.h): three rooms in a row, a door between the first
// two only. From the first room's lamp and from elements of its surfaces,
// every surface of the third room is hidden (by the wall, or in the
// shooter's plane), the second room's floor is not (the door), every segment between a shooter and
// a hidden surface is blocked (brute force over all surfaces), and both visibility strategies give
// 0 on the hidden surfaces' elements.
#include "solver/shot_occluders.h"

#include <gtest/gtest.h>

#include <random>

#include "solver/radiosity_visibility.h"
#include "solver/ray_visibility.h"
#include "tests/solver/radiosity_scenes.h"

namespace isolux {
namespace {

TEST(ShotOccluders, AWallHidesTheRoomBehindItAndADoorDoesNot) {
  std::vector<RadiositySurface> scene;
  test::addRoom(scene, 0, 4, 0, 5, 3, false, true);          // surfaces 0-7
  test::addRoom(scene, 4, 8, 0, 5, 3, true, false);          // 8-15, joined through the door
  test::addRoom(scene, 8.15, 12.15, 0, 5, 3, false, false);  // 16-23, a thick wall between
  const ElementMesh mesh = buildElementMesh(scene, 1.0);
  const SceneCulling culling(scene);
  const RayVisibility rays(scene);
  const BackprojectionVisibility exact(scene);

  // The lamp, then elements of the first room's floor, walls and desk.
  std::vector<std::pair<PolygonEmitter, int>> shots = {
      {PolygonEmitter::fromVertices(scene[6].outer, 1), 6}};
  for (std::size_t i = 0; i < mesh.elements.size(); i += 7) {
    const RadiosityElement& e = mesh.elements[i];
    if (e.surface >= 8) continue;
    const auto c = mesh.corners(e);
    shots.push_back({PolygonEmitter{{c[0], c[1], c[2]}, e.normal, 1}, e.surface});
  }
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  int hiddenThird = 0;
  for (const auto& [shooter, surface] : shots) {
    const ShotOccluders near(shooter, surface, mesh, culling);
    const auto byRays = rays.shot(shooter, surface, mesh);
    const auto byExact = exact.shot(shooter, surface, mesh);
    // Every surface of the third room hidden: by a wall, or in the
    // shooter's plane (floor to floor).
    for (std::size_t s = 16; s < 24; ++s) {
      EXPECT_TRUE(near.ofSurface(s).empty());
      EXPECT_TRUE(near.hidden(s)) << "shooter on " << surface << ", surface " << s;
      for (const RadiosityElement& e : mesh.elementsOf(s)) {
        const std::size_t i = static_cast<std::size_t>(&e - mesh.elements.data());
        EXPECT_EQ(byRays->factor(i), 0);
      }
    }
    if (surface == 6) {
      EXPECT_FALSE(near.hidden(8));  // the lamp sees the next floor
    }
    for (std::size_t s = 0; s < mesh.surfaceCount(); ++s) {
      if (!near.hidden(s)) continue;
      if (s >= 16) ++hiddenThird;
      // The oracle: random segments from the shooter to the surface in
      // front of it.
      for (int n = 0; n < 50; ++n) {
        double a = u(rng), b = u(rng);
        if (a + b > 1) {
          a = 1 - a;
          b = 1 - b;
        }
        const Vec3d p = shooter.vertices[0] + a * (shooter.vertices[1] - shooter.vertices[0]) +
                        b * (shooter.vertices[2] - shooter.vertices[0]);
        const Vec3d q = test::pointOn(scene[s].outer, rng);
        if (dot(shooter.normal, q - p) <= 1e-9) continue;  // behind the shooter: no light
        bool blocked = false;
        for (std::size_t k = 0; k < scene.size() && !blocked; ++k)
          blocked = static_cast<int>(k) != surface && k != s && test::crosses(p, q, scene[k]);
        ASSERT_TRUE(blocked) << "shooter on " << surface << " sees surface " << s;
      }
      for (const RadiosityElement& e : mesh.elementsOf(s)) {
        const std::size_t i = static_cast<std::size_t>(&e - mesh.elements.data());
        EXPECT_EQ(byRays->factor(i), 0);
        EXPECT_EQ(byExact->factor(i), 0);
      }
    }
  }
  EXPECT_EQ(hiddenThird, 8 * static_cast<int>(shots.size()));
}

}  // namespace
}  // namespace isolux
