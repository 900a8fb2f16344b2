// Candidate occluders per receiver tile (meshing/candidate_tiles.h): for
// every point of the receiver, the occluders its own shaft keeps (the
// brute-force oracle: OccluderSet::candidatesAmong over the receiver's
// whole list) are all in its tile's list, in the same order, so that
// culling the tile's list by the point's shaft gives exactly the list the
// point had before.
#include "meshing/candidate_tiles.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "meshing/shaft.h"
#include "tests/meshing/visibility_oracle.h"
#include "tests/sampling/helpers.h"

namespace isolux {
namespace {

using testing::rectangleDown;
using testing::rectangleUp;

// Random boxes (no bottoms) on a 6 x 4 m floor, the floor itself among
// the occluders as id 0 (it never blocks its own light: excluded).
OccluderSet boxes(int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Occluder> list{{rectangleUp(0, 6, 0, 4, 0), 0}};
  auto add = [&](std::vector<Vec3d> v) {
    list.push_back({std::move(v), static_cast<int>(list.size())});
  };
  for (int i = 0; i < count; ++i) {
    const double sx = 0.2 + 0.6 * unit(rng), sy = 0.2 + 0.6 * unit(rng), h = 0.3 + unit(rng);
    const double x0 = (6 - sx) * unit(rng), y0 = (4 - sy) * unit(rng);
    const double x1 = x0 + sx, y1 = y0 + sy;
    add(rectangleUp(x0, x1, y0, y1, h));
    add({{x0, y0, 0}, {x1, y0, 0}, {x1, y0, h}, {x0, y0, h}});
    add({{x1, y0, 0}, {x1, y1, 0}, {x1, y1, h}, {x1, y0, h}});
    add({{x1, y1, 0}, {x0, y1, 0}, {x0, y1, h}, {x1, y1, h}});
    add({{x0, y1, 0}, {x0, y0, 0}, {x0, y0, h}, {x0, y1, h}});
  }
  // A tilted panel hanging over the middle.
  add({{2.0, 1.0, 1.6}, {3.5, 1.0, 1.9}, {3.5, 2.5, 1.9}, {2.0, 2.5, 1.6}});
  return OccluderSet(std::move(list));
}

TEST(CandidateTiles, EveryPointsShaftCandidatesAreInItsTilesListInOrder) {
  const OccluderSet occluders = boxes(25, 3);
  const std::vector<Vec3d> floor = rectangleUp(0, 6, 0, 4, 0);
  const ReceiverPlane plane = ReceiverPlane::of(floor);
  const int floorId[] = {0};
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0, 1);
  std::size_t kept = 0, listed = 0, all = 0;
  for (const std::vector<Vec3d>& lamp :
       {rectangleDown(1, 1.6, 1, 1.6, 2.8), rectangleDown(3.5, 5.5, 2.8, 3.2, 2.5)}) {
    const Shaft receiverShaft(lamp, floor);
    const std::vector<int> among = occluders.candidates(receiverShaft, floorId);
    ASSERT_GT(among.size(), 20u);
    for (int across : {1, 7, 32}) {
      const CandidateTiles tiles(plane, lamp, occluders, among, across);
      EXPECT_GE(tiles.tilesU(), tiles.tilesV());
      for (int i = 0; i < 3000; ++i) {
        // Points anywhere on the receiver, a third of them on tile borders
        // and the receiver's edges (where the index rounds either way).
        Vec2d q{6 * unit(rng), 4 * unit(rng)};
        if (i % 3 == 0) q.x = std::round(q.x * tiles.tilesU() / 6) * 6 / tiles.tilesU();
        if (i % 5 == 0) q.y = std::round(q.y);
        const Vec3d p = plane.toWorld(q);
        const Shaft point(lamp, std::span<const Vec3d>(&p, 1));
        const std::vector<int> expected = occluders.candidatesAmong(point, among);
        const std::span<const int> tile = tiles.near(q);
        ASSERT_TRUE(std::is_sorted(tile.begin(), tile.end()));
        ASSERT_TRUE(std::includes(tile.begin(), tile.end(), expected.begin(), expected.end()))
            << "at " << q.x << " " << q.y << " with " << across << " tiles across";
        EXPECT_EQ(occluders.candidatesAmong(point, tile), expected);
        kept += expected.size();
        listed += tile.size();
        all += among.size();
      }
    }
  }
  // The tiles must cull (else they would be pointless): with 32 tiles
  // across, far fewer than the receiver's list on average.
  EXPECT_LT(listed, all / 2) << "kept " << kept;
}

TEST(CandidateTiles, NoCandidatesGiveEmptyTiles) {
  const OccluderSet occluders = boxes(3, 4);
  const std::vector<Vec3d> floor = rectangleUp(0, 6, 0, 4, 0);
  const CandidateTiles tiles(ReceiverPlane::of(floor), rectangleDown(1, 2, 1, 2, 3), occluders, {},
                             8);
  EXPECT_TRUE(tiles.near({0.5, 0.5}).empty());
  EXPECT_TRUE(tiles.near({-1, 9}).empty());  // off the receiver: the nearest tile
}

}  // namespace
}  // namespace isolux
