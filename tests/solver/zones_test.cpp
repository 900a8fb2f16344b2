// Zones (solver/zones.h): closed rooms apart, rooms joined by a door or an
// opening together, an open-plan room with a partition one zone, touching
// boxes apart, a box that could block inside a room joined to it; and the
// property that makes zones safe: between two surfaces of different zones
// that face each other, every segment is blocked (brute force over random
// segments on rows of rooms with random doors).
#include "solver/zones.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/polygon.h"
#include "tests/solver/radiosity_scenes.h"

namespace isolux {
namespace {

using test::addRoom;
using test::crosses;
using test::planeX;
using test::pointOn;
using test::surface;

std::size_t zoneCount(const std::vector<RadiositySurface>& s) {
  return findZones(s).members.size();
}

TEST(Zones, ClosedRoomsWithThickWallsAreApart) {
  std::vector<RadiositySurface> s;
  addRoom(s, 0, 4, 0, 5, 3);
  addRoom(s, 4.15, 8.15, 0, 5, 3);
  addRoom(s, 8.3, 11.3, 0, 5, 3);
  const SceneZones z = findZones(s);
  ASSERT_EQ(z.members.size(), 3u);
  for (std::size_t i = 0; i < s.size(); ++i)
    EXPECT_EQ(z.zoneOf[i], static_cast<int>(i / 8)) << i;
  EXPECT_GT(z.counts.separatedPairs, 0u);  // the floors face the other rooms' ceilings
  EXPECT_EQ(z.counts.joinedForBlocking, 0u);
}

TEST(Zones, RoomsBackToBackOnOneWallPlaneAreApart) {
  // Each room's wall at x = 4, facing into its own room: they lie on each
  // other's box faces, and neither blocks inside the other.
  std::vector<RadiositySurface> s;
  addRoom(s, 0, 4, 0, 5, 3);
  addRoom(s, 4, 8, 0, 5, 3);
  EXPECT_EQ(zoneCount(s), 2u);
}

TEST(Zones, TouchingAndDistantBoxesAtScaleExtremes) {
  for (double scale : {1e-3, 1.0, 1e5}) {
    std::vector<RadiositySurface> s;
    addRoom(s, 0, 4, 0, 5, 3);
    addRoom(s, 4, 8, 0, 5, 3);
    addRoom(s, 0, 4, 5, 10, 3);  // touching along y = 5 too
    for (RadiositySurface& r : s) {
      for (Vec3d& p : r.outer)
        p = p * scale + Vec3d{1e3 * scale, -2e3 * scale, 0};
      for (std::vector<Vec3d>& hole : r.holes)
        for (Vec3d& p : hole)
          p = p * scale + Vec3d{1e3 * scale, -2e3 * scale, 0};
    }
    EXPECT_EQ(zoneCount(s), 3u) << scale;
  }
}

TEST(Zones, ALongCorridorBesideClosedRoomsIsApart) {
  // Rooms of 4 x 5 m in a row, thick walls, a 2 m corridor along them all:
  // no single wall covers the shaft from a room's floor to the corridor's
  // far ceiling, but each room is a closed shell.
  std::vector<RadiositySurface> s;
  for (int k = 0; k < 4; ++k)
    addRoom(s, 4.15 * k, 4.15 * k + 4, 0, 5, 3);
  addRoom(s, 0, 16.45, 5.15, 7.15, 3);
  const SceneZones z = findZones(s);
  EXPECT_EQ(z.members.size(), 5u);
  EXPECT_EQ(z.counts.shells, 5u);
}

TEST(Zones, ADoorJoinsTwoRooms) {
  // Thin walls with a door in both: the floors see each other through it.
  std::vector<RadiositySurface> s;
  addRoom(s, 0, 4, 0, 5, 3, false, true);
  addRoom(s, 4, 8, 0, 5, 3, true, false);
  EXPECT_EQ(zoneCount(s), 1u);
  // A door in one wall only: the other wall still covers every shaft.
  std::vector<RadiositySurface> t;
  addRoom(t, 0, 4, 0, 5, 3, false, true);
  addRoom(t, 4, 8, 0, 5, 3, false, false);
  EXPECT_EQ(zoneCount(t), 2u);
}

TEST(Zones, AnOpenPlanRoomWithAPartitionIsOneZone) {
  std::vector<RadiositySurface> s;
  addRoom(s, 0, 8, 0, 5, 3);
  // A partition across the whole width but not to the ceiling, both sides.
  s.push_back(surface(planeX(4, 0, 5, 0, 1.5, true)));
  s.push_back(surface(planeX(4, 0, 5, 0, 1.5, false)));
  const SceneZones z = findZones(s);
  EXPECT_EQ(z.members.size(), 1u);
}

TEST(Zones, ABoxThatCouldBlockInsideARoomIsJoinedToIt) {
  // A hollow box whose faces all face its inside: they exchange light only
  // among themselves, but they stand between the room's surfaces, so the
  // room's zone must hold them.
  std::vector<RadiositySurface> s;
  addRoom(s, 0, 8, 0, 5, 3);
  s.erase(s.end() - 1);  // no desk
  addRoom(s, 3, 5, 1.5, 3.5, 2);
  s.erase(s.end() - 2, s.end());  // no lamp nor desk inside it
  // Lift it off the floor so that the room's floor and ceiling face its sides.
  for (std::size_t i = s.size() - 6; i < s.size(); ++i)
    for (Vec3d& p : s[i].outer)
      p.z += 0.5;
  const SceneZones z = findZones(s);
  EXPECT_EQ(z.members.size(), 1u);
  EXPECT_GT(z.counts.joinedForBlocking, 0u);
}

TEST(Zones, EverySegmentBetweenZonesIsBlocked) {
  std::mt19937 rng(7);
  std::bernoulli_distribution coin(0.4);
  for (int trial = 0; trial < 6; ++trial) {
    // A row of rooms with thin walls; each shared wall has a door or not.
    std::vector<RadiositySurface> s;
    const int rooms = 4;
    std::vector<bool> door(rooms + 1, false);
    for (int k = 1; k < rooms; ++k)
      door[static_cast<std::size_t>(k)] = coin(rng);
    for (int k = 0; k < rooms; ++k)
      addRoom(s, 4.0 * k, 4.0 * (k + 1), 0, 5, 3, door[static_cast<std::size_t>(k)],
              door[static_cast<std::size_t>(k + 1)]);
    const SceneZones z = findZones(s);
    int expected = rooms;
    for (int k = 1; k < rooms; ++k)
      expected -= door[static_cast<std::size_t>(k)] ? 1 : 0;
    EXPECT_EQ(z.members.size(), static_cast<std::size_t>(expected)) << trial;
    for (std::size_t i = 0; i < s.size(); ++i)
      for (std::size_t j = i + 1; j < s.size(); ++j) {
        if (z.zoneOf[i] == z.zoneOf[j]) continue;
        for (int n = 0; n < 40; ++n) {
          const Vec3d a = pointOn(s[i].outer, rng), b = pointOn(s[j].outer, rng);
          const Vec3d ni = normalize(newellNormal(s[i].outer)),
                      nj = normalize(newellNormal(s[j].outer));
          if (dot(ni, b - a) <= 1e-9 || dot(nj, a - b) <= 1e-9) continue;  // not facing there
          bool blocked = false;
          for (std::size_t k = 0; k < s.size() && !blocked; ++k)
            blocked = k != i && k != j && crosses(a, b, s[k]);
          ASSERT_TRUE(blocked) << "trial " << trial << ": " << i << " sees " << j;
        }
      }
  }
}

}  // namespace
}  // namespace isolux
