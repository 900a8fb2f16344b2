// Where a shadowed solve spends its time: every receiver of a scene that an
// occluder shadows, solved one after the other on its discontinuity mesh
// (solver/shadowed_direct.h), one line per receiver as it finishes (so a
// receiver that takes long is visible while it runs): candidates per
// emitter, segments, faces, triangles, exact evaluations and the seconds of
// each phase.
//
//   isolux_bench_shadow_profile SCENE.json [--events all|extremal]
//       [--tolerance T] [--only K]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "app/occlusion.h"
#include "io/receivers.h"
#include "io/scene.h"
#include "sampling/face_reconstruction.h"
#include "sampling/line_sampling.h"
#include "solver/shadowed_direct.h"

using namespace isolux;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: %s SCENE.json [--events all|extremal] [--tolerance T] [--only K]\n",
                 argv[0]);
    return 2;
  }
  ShadowedOptions options;
  int only = -1;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--events") options.events.interiorEvents = value != "extremal";
    if (flag == "--tolerance") options.tolerance = std::stod(value);
    if (flag == "--only") only = std::stoi(value);
  }
  try {
    const Scene scene = readScene(argv[1]);
    const std::vector<Receiver> receivers = receiversOf(scene);
    const DirectLight light = directLightOf(scene);
    LineOptions line;
    line.tolerance = options.tolerance;
    std::printf("%5s %-24s %6s %7s %7s %8s %9s %8s %8s %8s %8s %8s\n", "k", "receiver", "shadow",
                "segs", "faces", "tris", "exact", "t_segs", "t_mesh", "t_class", "t_field",
                "total");
    double total = 0;
    for (std::size_t k = 0; k < receivers.size(); ++k) {
      if (only >= 0 && static_cast<int>(k) != only) continue;
      const Receiver& r = receivers[k];
      std::vector<int> ids(r.faces.begin(), r.faces.end());
      std::fprintf(stderr, "receiver %zu (%s)...\r", k, r.name.c_str());
      const auto start = std::chrono::steady_clock::now();
      const ShadowedReceiver s =
          solveShadowedReceiver(light, {r.outer, r.holes, ids},
                                reconstructFace(light.emitters(), r.outer, line), options);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      total += seconds;
      if (!s.shadowed) continue;
      std::size_t candidates = 0;
      for (const std::vector<int>& c : s.candidates)
        candidates += c.size();
      std::printf("%5zu %-24.24s %6zu %7zu %7zu %8zu %9llu %8.3f %8.3f %8.3f %8.3f %8.3f\n", k,
                  r.name.c_str(), candidates, s.segments.size(), s.mesh->faces().size(),
                  s.field.triangles.size(), static_cast<unsigned long long>(s.exactEvaluations),
                  s.seconds.segments, s.seconds.mesh, s.seconds.classify, s.seconds.field, seconds);
      std::fflush(stdout);
    }
    std::printf("total %.3f s\n", total);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
