// The room of the discontinuity-meshing benchmarks (issue #6): a 10 x 10 m
// floor under 4 square emitters at 3 m and N random axis-aligned boxes
// standing on it, the same on every machine. Used by bench/meshing_bench.cpp
// and bench/shadow_profile.cpp.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "meshing/discontinuities.h"
#include "meshing/occluders.h"
#include "sampling/emitter.h"

namespace isolux {

constexpr double kRoom = 10, kCeiling = 3, kEmitterSize = 0.6;
constexpr int kFloorId = 0;

// Uniform doubles in [lo, hi) from the standard Mersenne twister, mapped by
// hand (std::uniform_real_distribution is not the same on every library):
// the same room on every machine.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(engine_() >> 11) * 0x1p-53;
  }

 private:
  std::mt19937_64 engine_;
};

struct Room {
  std::vector<Vec3d> floor;
  ReceiverPlane receiver;
  std::vector<PolygonEmitter> emitters;
  OccluderSet occluders;  // the floor (id 0) and every box face
};

// The faces of the box [x0, x1] x [y0, y1] x [0, h], counter-clockwise seen
// from outside; the bottom face only if asked.
inline void addBox(double x0, double x1, double y0, double y1, double h, bool bottom,
                   std::vector<Occluder>& out) {
  auto add = [&](std::vector<Vec3d> v) {
    out.push_back({std::move(v), static_cast<int>(out.size())});
  };
  add({{x0, y0, h}, {x1, y0, h}, {x1, y1, h}, {x0, y1, h}});
  add({{x0, y0, 0}, {x1, y0, 0}, {x1, y0, h}, {x0, y0, h}});
  add({{x1, y1, 0}, {x0, y1, 0}, {x0, y1, h}, {x1, y1, h}});
  add({{x0, y1, 0}, {x0, y0, 0}, {x0, y0, h}, {x0, y1, h}});
  add({{x1, y0, 0}, {x1, y1, 0}, {x1, y1, h}, {x1, y0, h}});
  if (bottom) add({{x0, y0, 0}, {x0, y1, 0}, {x1, y1, 0}, {x1, y0, 0}});
}

// N boxes of sides 0.3-1.0 m and heights 0.4-1.2 m at random places on the
// floor (they may overlap), 4 emitters facing down centred over the
// floor's quarters.
inline Room makeRoom(int boxes, bool bottoms, std::uint64_t seed = 6) {
  Room room;
  room.floor = {{0, 0, 0}, {kRoom, 0, 0}, {kRoom, kRoom, 0}, {0, kRoom, 0}};
  room.receiver = ReceiverPlane::of(room.floor);
  const double h = kEmitterSize / 2;
  for (double cx : {2.5, 7.5})
    for (double cy : {2.5, 7.5})
      room.emitters.push_back(PolygonEmitter::fromVertices({{cx - h, cy - h, kCeiling},
                                                            {cx - h, cy + h, kCeiling},
                                                            {cx + h, cy + h, kCeiling},
                                                            {cx + h, cy - h, kCeiling}},
                                                           1));
  std::vector<Occluder> occluders{{room.floor, kFloorId}};
  Random random(seed);
  for (int i = 0; i < boxes; ++i) {
    const double sx = random.uniform(0.3, 1.0), sy = random.uniform(0.3, 1.0);
    const double height = random.uniform(0.4, 1.2);
    const double x0 = random.uniform(0, kRoom - sx), y0 = random.uniform(0, kRoom - sy);
    addBox(x0, x0 + sx, y0, y0 + sy, height, bottoms, occluders);
  }
  room.occluders = OccluderSet(std::move(occluders));
  return room;
}

}  // namespace isolux
