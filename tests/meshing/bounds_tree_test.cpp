// The bounding-volume hierarchy of occluder boxes (meshing/bounds_tree.h)
// against a scan of every box, and OccluderSet::candidates (which queries
// it) against testing every occluder against the shaft.
#include "meshing/bounds_tree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "meshing/occluders.h"
#include "tests/sampling/helpers.h"

namespace isolux {
namespace {

TEST(BoundsTree, FindsExactlyTheOverlappingBoxes) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> unit(0, 1);
  auto randomBox = [&](double size) {
    const Vec3d p{10 * unit(rng), 10 * unit(rng), 3 * unit(rng)};
    Bounds b;
    b.extend(p);
    // Some flat boxes (planar polygons along an axis plane), and some that
    // share a face with another (touching counts as overlapping).
    const double flat = unit(rng) < 0.3 ? 0 : size * unit(rng);
    b.extend(p + Vec3d{size * unit(rng), size * unit(rng), flat});
    return b;
  };
  for (std::size_t count : {0u, 1u, 3u, 5u, 200u, 3000u}) {
    std::vector<Bounds> boxes;
    for (std::size_t k = 0; k < count; ++k)
      boxes.push_back(randomBox(k % 10 == 0 ? 4.0 : 0.5));
    const BoundsTree tree(boxes);
    for (int q = 0; q < 300; ++q) {
      Bounds query = randomBox(q % 3 == 0 ? 3.0 : 0.3);
      if (count > 0 && q % 5 == 0) {
        // A query that just touches a box's upper corner.
        const Bounds& b = boxes[static_cast<std::size_t>(q) % count];
        query = Bounds();
        query.extend(b.upper);
        query.extend(b.upper + Vec3d{0.2, 0.2, 0.2});
      }
      std::vector<int> expected, found;
      for (std::size_t k = 0; k < count; ++k)
        if (boxes[k].overlaps(query)) expected.push_back(static_cast<int>(k));
      tree.overlapping(query, found);
      std::sort(found.begin(), found.end());
      ASSERT_EQ(found, expected) << count << " boxes, query " << q;
    }
  }
}

TEST(BoundsTree, OccluderCandidatesEqualTestingEveryOccluder) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Occluder> list;
  for (int i = 0; i < 400; ++i) {
    const double x = 10 * unit(rng), y = 10 * unit(rng), z = 2.5 * unit(rng);
    const double s = 0.1 + 0.5 * unit(rng);
    list.push_back(
        {i % 2 == 0
             ? testing::rectangleUp(x, x + s, y, y + s, z)
             : std::vector<Vec3d>{{x, y, 0}, {x + s, y, 0}, {x + s, y, z + s}, {x, y, z + s}},
         i % 7});  // ids repeat: excluding one id drops several
  }
  const OccluderSet occluders(list);
  std::size_t kept = 0;
  for (int q = 0; q < 200; ++q) {
    const double x = 10 * unit(rng), y = 10 * unit(rng), s = 0.2 + 2 * unit(rng);
    const std::vector<Vec3d> lamp = testing::rectangleDown(x, x + 0.6, y, y + 0.6, 3);
    const std::vector<Vec3d> receiver = testing::rectangleUp(x - s, x + s, y - s, y + 0.5 * s, 0);
    const Shaft shaft(lamp, receiver);
    const int excluded[] = {q % 7};
    std::vector<int> expected;
    const double margin = 1e-9 * shaft.bounds().diagonal();
    for (std::size_t k = 0; k < list.size(); ++k)
      if (list[k].id != excluded[0] && shaft.mayIntersect(list[k].vertices, -margin))
        expected.push_back(static_cast<int>(k));
    ASSERT_EQ(occluders.candidates(shaft, excluded), expected) << q;
    kept += expected.size();
  }
  EXPECT_GT(kept, 400u);            // shafts hold occluders
  EXPECT_LT(kept, 200u * 400 / 4);  // and leave most out
}

}  // namespace
}  // namespace isolux
