// The frame-consistency experiment of `isolux reproduce --animation` (seed
// Sec. 6): a rectangular source moving in a straight line over a floor,
// reconstructed frame by frame with the structured method and with uniform
// bilinear cells at equal cost, and measured against the exact irradiance:
// per frame, the max relative error and the peak position error; between
// consecutive frames, the temporal error (how far the reconstruction's
// change from one frame to the next is from the exact change).
// docs/cli.md defines the metrics, docs/outputs.md the files.
#pragma once

#include <string>
#include <vector>

#include "core/vecmath.h"
#include "sampling/emitter.h"
#include "sampling/line_sampling.h"

namespace isolux {

// The sequence's geometry, built in code (no scene file), as suite 1 of
// scripts/make_reproduce_scenes.py: the 4 m x 3 m floor in z = 0 centred
// at the origin, facing +z; the 1 m (along x) x 0.6 m (along y) source of
// radiance 100 W/(m^2 sr), facing -z, centred at (x, 0.2, 1.2) with x from
// -2.5 m (frame 0) to 2.5 m (frame frames - 1) in equal steps.
std::vector<Vec3d> animationFloor();
Vec3d animationSourceCentre(int frame, int frames);
Emitter animationSource(int frame, int frames);

// The frames (0-based) shown in strip.png: 8 evenly spaced ones from the
// first to the last (rounded to the nearest), or every frame when there
// are fewer than 8.
std::vector<int> stripFrames(int frames);

// The means over the sequence, per method.
struct AnimationMeans {
  double maxRelative = 0, peakPositionError = 0, temporalError = 0;
};
struct AnimationSummary {
  AnimationMeans structured, linear;
  std::vector<std::string> paths;  // every file written, in order
};

// Runs the sequence and writes, each atomically, into `directory` (which
// must exist): frame_NNN.vtu (the structured reconstruction of each frame),
// structured.pvd (the ParaView time series of them), strip.png and
// animation.json. options.tolerance is the structured method's; raster is
// pixels per side of the error raster; frames >= 2.
AnimationSummary writeAnimation(const std::string& directory, const LineOptions& options,
                                int raster, int frames);

}  // namespace isolux
