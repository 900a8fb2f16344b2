// The images of `isolux reproduce --images`, like the seed's colour plates:
// for one configuration, the exact irradiance on the receiver, the
// structured and uniform bilinear reconstructions, their signed relative
// errors, and the structured method's sample grid, each as a float OpenEXR
// (the data) and a PNG (for looking at). docs/outputs.md describes them.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/vecmath.h"
#include "sampling/emitter.h"
#include "sampling/line_sampling.h"

namespace isolux {

// The configurations (1-based) that get images out of `count`: the first,
// the middle and the last, each once.
std::vector<int> imageConfigurations(int count);

// Writes DIRECTORY/suiteK_configNN_{exact,structured,linear,
// error_structured,error_linear,samples}.{exr,png}, raster x raster pixels
// over the receiver's bounding rectangle (rows from t = 1 at the top down
// to t = 0), each file atomically. Returns the paths written, in order.
std::vector<std::string> writeConfigurationImages(const std::string& directory, int suite,
                                                  int config, std::span<const Emitter> emitters,
                                                  std::span<const Vec3d> receiver,
                                                  const LineOptions& options, int raster);

}  // namespace isolux
