// The visibility strategies of interreflection: backprojection with its
// culls (surface shafts, element shafts, planes with both ends on one side)
// gives exactly what backprojection past every other surface gives; the
// enclosure strategy is the bare kernel and is chosen only for convex
// enclosures.
#include "solver/radiosity_visibility.h"

#include <gtest/gtest.h>

#include <random>

#include "meshing/backprojection.h"
#include "sampling/irradiance.h"
#include "tests/solver/radiosity_scenes.h"

namespace isolux {
namespace {

using test::furnishedCorner;
using test::openCorner;
using test::quad;

TEST(RadiosityVisibility, CulledBackprojectionEqualsBackprojectionPastEverything) {
  const auto scene = furnishedCorner();
  const ElementMesh mesh = buildElementMesh(scene, 0.3);
  const BackprojectionVisibility visibility(scene);
  // The oracle: every surface an occluder, all of them candidates but the
  // shooter's and the receiver's.
  std::vector<Occluder> occluders;
  for (std::size_t s = 0; s < scene.size(); ++s)
    occluders.push_back({scene[s].outer, static_cast<int>(s)});
  const OccluderSet all(occluders);

  std::mt19937_64 rng(11);
  std::uniform_int_distribution<std::size_t> pick(0, mesh.elements.size() - 1);
  int shadowed = 0, compared = 0;
  for (int trial = 0; trial < 12; ++trial) {
    // Shooters: the lamp itself, then random elements.
    PolygonEmitter shooter;
    int shooterSurface = 3;
    if (trial == 0) {
      shooter = PolygonEmitter::fromVertices(scene[3].outer, 1);
    } else {
      const RadiosityElement& e = mesh.elements[pick(rng)];
      const auto c = mesh.corners(e);
      shooter = PolygonEmitter{{c[0], c[1], c[2]}, e.normal, 1};
      shooterSurface = e.surface;
    }
    const auto shot = visibility.shot(shooter, shooterSurface, mesh);
    for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
      const RadiosityElement& e = mesh.elements[i];
      if (e.surface == shooterSurface) {
        EXPECT_EQ(shot->factor(i), 0);
        continue;
      }
      std::vector<int> candidates;
      for (std::size_t k = 0; k < scene.size(); ++k)
        if (static_cast<int>(k) != shooterSurface && static_cast<int>(k) != e.surface)
          candidates.push_back(static_cast<int>(k));
      const double expected = occludedFactor(shooter, e.centroid, e.normal, all, candidates).factor;
      const double unblocked =
          polygonFactor(shooter.vertices, shooter.normal, e.centroid, e.normal);
      EXPECT_NEAR(shot->factor(i), expected, 1e-12 * unblocked + 1e-300)
          << "trial " << trial << " element " << i;
      if (expected < unblocked * (1 - 1e-9)) ++shadowed;
      ++compared;
    }
  }
  EXPECT_GT(shadowed, 20) << "the scene must actually shadow";
  EXPECT_GT(compared, 1000);
}

TEST(RadiosityVisibility, EnclosureOnlyForConvexEnclosures) {
  const auto open = openCorner(grey(0.5), grey(0.5), 1);
  EXPECT_EQ(chooseVisibility(open)->name(), "enclosure");
  EXPECT_EQ(chooseVisibility(furnishedCorner())->name(), "rays");
  // The bare kernel: exactly polygonFactor, and 0 on the shooter's surface.
  const ElementMesh mesh = buildElementMesh(open, 0.5);
  const auto shot =
      UnoccludedVisibility().shot(PolygonEmitter::fromVertices(open[3].outer, 1), 3, mesh);
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    const RadiosityElement& e = mesh.elements[i];
    const double g =
        e.surface == 3 ? 0.0 : polygonFactor(open[3].outer, {0, 0, -1}, e.centroid, e.normal);
    EXPECT_EQ(shot->factor(i), g);
  }
}

}  // namespace
}  // namespace isolux
