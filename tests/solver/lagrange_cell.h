// The test oracle for cell meshes (solver/face_mesh.h): a quadrilateral
// cell's Lagrange interpolant of node values, written from the definition
// (bilinear on 4 nodes, biquadratic on 9 in the conventional node order)
// rather than from the code under test. Shared by the face-mesh and
// refined-mesh tests.
#pragma once

#include <vector>

#include "solver/face_mesh.h"

namespace isolux::testing {

// The Lagrange weight of node 0, 1 or 2 (at 0, 1/2, 1) at x in [0, 1].
inline double lagrangeQuadratic(int node, double x) {
  return node == 0 ? 2 * (x - 0.5) * (x - 1) : node == 1 ? 4 * x * (1 - x) : 2 * x * (x - 0.5);
}

// The cell's interpolant of `values` (indexed by the cell's nodes) at local
// (x, y) in [0, 1]^2.
inline double interpolateCell(const std::vector<double>& values, const FaceMeshCell& c, double x,
                              double y) {
  const std::vector<double>& e = values;
  if (c.nodeCount == 4)
    return (1 - x) * (1 - y) * e[c.nodes[0]] + x * (1 - y) * e[c.nodes[1]] + x * y * e[c.nodes[2]] +
           (1 - x) * y * e[c.nodes[3]];
  constexpr int kAt[9][2] = {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 0},
                             {2, 1}, {1, 2}, {0, 1}, {1, 1}};
  double sum = 0;
  for (int k = 0; k < 9; ++k)
    sum += lagrangeQuadratic(kAt[k][0], x) * lagrangeQuadratic(kAt[k][1], y) * e[c.nodes[k]];
  return sum;
}

}  // namespace isolux::testing
