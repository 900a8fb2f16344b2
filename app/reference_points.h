// Where `isolux reference` samples a scene: deterministic, stratified
// points on every receiver (io/receivers.h), each with its receiver's id,
// so that a solve's field can be compared with the reference surface by
// surface (`isolux compare`).
#pragma once

#include <span>
#include <vector>

#include "core/vecmath.h"
#include "io/receivers.h"

namespace isolux {

struct ReferencePoint {
  int surfaceId = 0;  // the receiver's id (field.vtu's surface_id)
  Vec3d position;     // m, on the receiver's plane, inside its region
  Vec3d normal;       // the receiver's unit front normal
};

// The number of points on a receiver of `area` m^2: at least `perReceiver`,
// and `perSquareMetre` per m^2 (rounded up), at most 10000.
int referencePointCount(double area, int perReceiver, double perSquareMetre);

// referencePointCount points on each receiver, in receiver order. The region
// (outer loop less holes) is triangulated (core/triangulate.h); point j of
// N picks its triangle by area at (j + 1/2) / N (stratified in area), and
// its place in the triangle from the Halton pair (base 2, base 3) of j + 1,
// pulled 1% of the way to the triangle's centroid so that no point lies on
// an edge, where the field's value depends on which side is probed.
std::vector<ReferencePoint> referencePoints(std::span<const Receiver> receivers, int perReceiver,
                                            double perSquareMetre = 0);

}  // namespace isolux
