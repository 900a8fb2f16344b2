// Diffuse emitters of uniform radiance: planar polygons and discs.
#pragma once

#include <span>
#include <variant>
#include <vector>

#include "core/vecmath.h"

namespace isolux {

// A simple planar polygon (convex or not) emitting from its front face.
// Vertices are counter-clockwise seen from the front (right-hand rule).
struct PolygonEmitter {
  std::vector<Vec3d> vertices;
  Vec3d normal;         // unit front normal (Newell's, from the vertex order)
  double radiance = 1;  // L, W/(m^2 sr) (cd/m^2 in photometric scenes)

  // Computes the normal from the vertices; they must form a valid polygon
  // (core/polygon.h checkPolygon).
  static PolygonEmitter fromVertices(std::vector<Vec3d> vertices, double radiance);
};

// A disc emitting from the side its normal points to.
struct DiscEmitter {
  Vec3d center;
  Vec3d normal;  // unit front normal
  double radius = 1;
  double radiance = 1;
};

using Emitter = std::variant<PolygonEmitter, DiscEmitter>;

}  // namespace isolux
