// Direct light for the uniform element-meshing baseline (`isolux solve
// --method elements`, docs/radiosity.md): the conventional radiosity code
// isolux replaces. Every surface is cut into uniform triangles
// (solver/radiosity_elements.h) and the direct irradiance is computed at
// every element vertex, from the exact kernel (sampling/irradiance.h) with
// visibility by shadow rays or by exact backprojection; inside an element
// the field is the linear interpolant of its three vertex values (Gouraud).
//
// Why vertices and not centroids: the output is linear per element, and a
// vertex value is exactly what that interpolant needs. Centroid values
// would have to be averaged to the vertices, which smears a shadow edge
// over two elements and is one-sided (biased) along every boundary; a
// vertex is also shared by about six elements, so the same number of
// evaluations buys a finer mesh. This is the stronger of the two
// baselines.
//
// A vertex on a surface's boundary takes its value a millionth of the way
// towards an element's centroid, just inside: the limit of the field from
// inside the element. At the vertex itself the kernel can jump: where a
// wall meets an emitting ceiling, the wall's top vertices lie in the
// emitter's plane and would get 0 instead of the limit (about L pi / 2),
// taking a third of the direct light off every element along the edge.
//
// Per (surface, emitter) pair: the pair is culled when the emitter cannot
// light the surface (solver/direct.h canLight); the occluders in the shaft
// of the emitter and the whole surface are found once (DirectLight::
// candidates); with none, every vertex gets the plain kernel. Otherwise,
// per vertex:
//  - kRays: the rule of solver/ray_visibility.h (kSubPatches): the emitter
//    cut into k x k sub-triangles per triangle, one shadow ray from the
//    vertex to each sub-patch's centroid (cut at both ends,
//    solver/shadow_segment.h); the kernel of the sub-patches whose ray is
//    free. Exact where each sub-patch is wholly visible or hidden.
//  - kBackprojection: DirectLight::factor, exact visibility at the point.
// One kernel evaluation per vertex per emitter that can light its surface
// is counted, as the structured solve counts its samples (one per point
// per emitter).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/colour.h"
#include "solver/direct_light.h"
#include "solver/radiosity_elements.h"

namespace isolux {

struct ElementDirectOptions {
  enum class Visibility { kNone, kRays, kBackprojection };
  // kNone: nothing blocks (the caller asserts it), the kernel alone.
  Visibility visibility = Visibility::kRays;
  int subdivisions = 4;  // kRays: k >= 1, k^2 sub-patches (rays) per emitter triangle
};

struct ElementDirectResult {
  std::vector<Rgb> vertexIrradiance;  // per mesh vertex, W/m^2 per channel (lx: photometric)
  // Per mesh surface: kernel evaluations (vertex x emitter pairs not culled).
  std::vector<std::uint64_t> evaluations;
  std::uint64_t shadowRays = 0;       // traced, kRays
  std::uint64_t backprojections = 0;  // exact visibility computations, kBackprojection
  // Per mesh surface: the emitters that cannot light it (canLight), culled.
  std::vector<std::uint64_t> culledEmitters;
};

// The direct irradiance at every vertex of `mesh` (built from `surfaces`
// by buildElementMesh), on the plane and with the front normal of its
// surface. `light` holds the emitters (radiance =
// luminance, io/scene.h Scene::emitters) and the occluders; `radiances[e]`
// is emitter e's colour. `ownIds[s]` are the occluder ids that make up mesh
// surface s (its faces; an emitter's own surface): they never block it.
// In parallel (TBB) over vertices; deterministic. Throws
// UnsupportedOcclusion (solver/direct_light.h) for a disc emitter that an
// occluder may shadow, with kBackprojection.
ElementDirectResult elementDirect(std::span<const RadiositySurface> surfaces,
                                  const ElementMesh& mesh, const DirectLight& light,
                                  std::span<const Rgb> radiances,
                                  std::span<const std::vector<int>> ownIds,
                                  const ElementDirectOptions& options);

// Where elementDirect evaluates each vertex of the mesh: the vertex
// itself, or for a vertex on its surface's boundary (an end of an edge that
// only one element has) a point 1e-6 of the way towards the centroid of an
// element around it.
std::vector<Vec3d> vertexEvaluationPoints(const ElementMesh& mesh);

// The mean of the three vertex values of every element: the Gouraud
// interpolant at its centroid (the first bounce of interreflection).
std::vector<Rgb> elementCentroidValues(const ElementMesh& mesh, std::span<const Rgb> vertexValues);

}  // namespace isolux
