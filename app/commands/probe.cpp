// `isolux probe FIELD.vtu --points POINTS.csv [--out OUT.csv]`: the
// irradiance that a field file written by `isolux solve` holds at receiver
// points, interpolated with VTK's own shape functions (io/field_vtk.h). See
// docs/cli.md.
#include <cstdio>
#include <optional>
#include <vector>

#include "app/arguments.h"
#include "app/commands/commands.h"
#include "app/output.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/field_vtk.h"
#include "io/points.h"

namespace isolux {

namespace {

constexpr const char* kHelp =
    R"(Usage: isolux probe FIELD.vtu --points POINTS.csv [--out OUT.csv]

The irradiance stored in a field file (DIR/field.vtu from 'isolux solve') at
each receiver point, interpolated in the cell that holds the point, exactly
as ParaView interpolates it.

  FIELD.vtu            the field file
  --points POINTS.csv  the receiver points: a header x,y,z,nx,ny,nz, then
                       one point and its front normal per line (as for
                       'isolux irradiance')
  --out OUT.csv        write the result to OUT.csv (atomically) instead of
                       to standard output
  -h, --help           show this help

A point takes the value of the surface it lies on (within 1e-6 of the
field's size) whose front faces along its normal (cosine at least
1 - 1e-6); a point on no such surface gets E = nan.
Output: CSV with columns x,y,z,nx,ny,nz,E (normals normalized; E in the
field's unit, W/m^2 or lx), every number printed with %.17g.
Exit status: 0 on success, 2 for bad input or usage (no output written),
1 for an internal error.
)";

constexpr OptionSpec kOptions[] = {{"points", true}, {"out", true}};

}  // namespace

int runProbe(std::span<const std::string> args) {
  const Arguments arguments = parseArguments(args, kOptions, "probe");
  if (printedHelp(arguments, kHelp)) return 0;
  onePositional(arguments, "probe", "FIELD.vtu");
  const std::optional<std::string> pointsPath = arguments.value("points");
  if (!pointsPath)
    throw UsageError("probe: missing --points POINTS.csv (see 'isolux probe --help')");
  const std::string& fieldPath = arguments.positional[0];
  const std::optional<std::string> outPath = arguments.value("out");

  // Validate everything before touching the output.
  if (outPath) {
    const std::string inputs[] = {fieldPath, *pointsPath};
    checkNotAnInput(*outPath, inputs);
  }
  const ReceiverPoints points = readPoints(*pointsPath);
  CommandOutput output(outPath);
  output.write(
      formatIrradianceCsv(points, probeFieldVtu(fieldPath, points.positions, points.normals)));
  return 0;
}

}  // namespace isolux
