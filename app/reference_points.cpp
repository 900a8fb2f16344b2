// Stratified reference points on receivers (app/reference_points.h).
#include "app/reference_points.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.h"
#include "core/polygon.h"
#include "core/triangulate.h"

namespace isolux {

namespace {

// The radical inverse of i in `base` (the Halton sequence's coordinate).
double radicalInverse(std::uint64_t i, std::uint64_t base) {
  double result = 0, scale = 1.0 / static_cast<double>(base);
  for (; i > 0; i /= base, scale /= static_cast<double>(base))
    result += static_cast<double>(i % base) * scale;
  return result;
}

}  // namespace

int referencePointCount(double area, int perReceiver, double perSquareMetre) {
  const double byArea = std::ceil(perSquareMetre * area);
  return byArea > perReceiver ? static_cast<int>(std::min(byArea, 10000.0)) : perReceiver;
}

std::vector<ReferencePoint> referencePoints(std::span<const Receiver> receivers, int perReceiver,
                                            double perSquareMetre) {
  ISOLUX_CHECK_GE(perReceiver, 1);
  std::vector<ReferencePoint> out;
  for (const Receiver& receiver : receivers) {
    const Vec3d normal = normalize(newellNormal(receiver.outer));
    // The region's vertices as triangulatePolygon numbers them: the outer
    // loop, then each hole.
    std::vector<Vec3d> vertices = receiver.outer;
    for (const std::vector<Vec3d>& hole : receiver.holes)
      vertices.insert(vertices.end(), hole.begin(), hole.end());
    std::vector<std::array<Vec3d, 3>> triangles;
    std::vector<double> cumulative;
    double area = 0;
    for (const Triangle& t : triangulatePolygon(receiver.outer, receiver.holes)) {
      const std::array<Vec3d, 3> tri = {vertices[static_cast<std::size_t>(t[0])],
                                        vertices[static_cast<std::size_t>(t[1])],
                                        vertices[static_cast<std::size_t>(t[2])]};
      area += 0.5 * length(cross(tri[1] - tri[0], tri[2] - tri[0]));
      triangles.push_back(tri);
      cumulative.push_back(area);
    }
    ISOLUX_CHECK(!triangles.empty() && area > 0);
    const int count = referencePointCount(area, perReceiver, perSquareMetre);
    for (int j = 0; j < count; ++j) {
      const double target = (j + 0.5) / count * area;
      const std::size_t k = std::min(
          static_cast<std::size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), target) -
                                   cumulative.begin()),
          triangles.size() - 1);
      const std::array<Vec3d, 3>& t = triangles[k];
      const auto index = static_cast<std::uint64_t>(j + 1);
      const double s = std::sqrt(radicalInverse(index, 2)), u = radicalInverse(index, 3);
      const Vec3d p = (1 - s) * t[0] + s * (1 - u) * t[1] + s * u * t[2];
      const Vec3d centroid = (t[0] + t[1] + t[2]) / 3.0;
      out.push_back({receiver.id, p + 0.01 * (centroid - p), normal});
    }
  }
  return out;
}

}  // namespace isolux
