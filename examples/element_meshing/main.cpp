// An element-meshing radiosity program's direct-light step, with isolux's
// mesh and values in place of its own: each receiver's cells become the
// program's elements (a shadowed receiver's are its discontinuity mesh),
// and the direct light at each element's centroid comes with the bound
// that holds there. Prints one line per receiver, then the worst bound.
//
//   element_meshing SCENE.json [TOLERANCE]
#include <isolux/isolux.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: element_meshing SCENE.json [TOLERANCE]\n");
    return 2;
  }
  try {
    const isolux::api::Scene scene = isolux::api::Scene::read(argv[1]);
    isolux::api::SolveOptions options;
    options.tolerance = argc > 2 ? std::stod(argv[2]) : 0.05;
    options.interreflection = false;  // the program reflects light itself
    const isolux::api::Field field = isolux::api::solve(scene, options);
    double worst = 0;
    for (const isolux::api::Receiver& receiver : field.receivers()) {
      const isolux::api::Mesh mesh = field.mesh(receiver.id);
      std::vector<isolux::api::Vec3> centroids;
      int shadowed = 0;
      for (const isolux::api::Mesh::Cell& cell : mesh.cells) {
        if (!cell.inside) continue;  // outside the polygon: not an element
        isolux::api::Vec3 c{0, 0, 0};
        const int corners = cell.type == 5 || cell.type == 22 ? 3 : 4;
        for (int k = 0; k < corners; ++k)
          for (int a = 0; a < 3; ++a)
            c[a] += mesh.points[cell.nodes[k]][a] / corners;
        centroids.push_back(c);
        shadowed += cell.region != isolux::api::Mesh::kLit;
      }
      double sum = 0, peak = 0, bound = 0;
      for (const isolux::api::Sample& s : field.sample(centroids)) {
        sum += s.value;
        peak = std::max(peak, s.value);
        bound = std::max(bound, s.bound);
      }
      bound = peak > 0 ? bound / peak : 0;  // relative to the receiver's brightest element
      worst = std::max(worst, bound);
      std::printf("%-24s %6zu elements (%d in shadow), mean E %.6g, worst bound %.3g%%\n",
                  receiver.name.c_str(), centroids.size(), shadowed,
                  sum / static_cast<double>(std::max<std::size_t>(centroids.size(), 1)),
                  100 * bound);
    }
    std::printf("isolux %s: worst relative bound %.3g%%\n", isolux::api::version(), 100 * worst);
    return 0;
  } catch (const isolux::api::Error& e) {
    std::fprintf(stderr, "element_meshing: %s\n", e.what());
    return 2;
  }
}
