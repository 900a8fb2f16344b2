// `isolux export FIELD.vtu --elements MAX_EDGE --format ply|vtp --out FILE`:
// a solved field as a triangle mesh of small elements with the field's
// values at the vertices (seed Sec. 4.1; io/element_mesh.h). See
// docs/cli.md and docs/outputs.md.
#include <cstdio>
#include <optional>
#include <string>

#include "app/arguments.h"
#include "app/commands/commands.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/element_mesh.h"
#include "io/element_vtp.h"
#include "io/field_lookup.h"
#include "io/field_vtk.h"
#include "io/option_values.h"
#include "io/ply.h"

namespace isolux {

namespace {

constexpr const char* kHelp =
    R"(Usage: isolux export FIELD.vtu --elements MAX_EDGE --format ply|vtp --out FILE
                     [--ascii]

Every surface of a field file (DIR/field.vtu from 'isolux solve') as a
triangle mesh with no edge longer than MAX_EDGE, carrying the field's
irradiance and radiosity (R, G, B) at its vertices: the drop-in for element
meshing in rendering pipelines (docs/outputs.md describes both formats).

  FIELD.vtu           the field file
  --elements MAX_EDGE the longest element edge, m, > 0
  --format ply|vtp    PLY (binary little-endian; --ascii for text) or VTK
                      XML PolyData for ParaView
  --out FILE          the mesh, written atomically
  --ascii             PLY only: ASCII instead of binary
  -h, --help          show this help

Exit status: 0 on success, 2 for bad input or usage (no output written),
1 for an internal error.
)";

constexpr OptionSpec kOptions[] = {
    {"elements", true}, {"format", true}, {"out", true}, {"ascii", false}};

[[noreturn]] void usage(const std::string& problem) {
  throw UsageError("export: " + problem);
}

}  // namespace

int runExport(std::span<const std::string> args) {
  const Arguments arguments = parseArguments(args, kOptions, "export");
  if (printedHelp(arguments, kHelp)) return 0;
  onePositional(arguments, "export", "FIELD.vtu");
  const std::optional<std::string> elements = arguments.value("elements");
  if (!elements) usage("missing --elements MAX_EDGE, the longest element edge in m");
  const double maxEdge = numberOption("export", "elements", *elements);
  if (!(maxEdge > 0)) usage("--elements: must be > 0 (m), got " + *elements);
  const std::optional<std::string> format = arguments.value("format");
  if (!format || (*format != "ply" && *format != "vtp"))
    usage("--format: expected ply or vtp" + (format ? ", got '" + *format + "'" : std::string()));
  if (arguments.flag("ascii") && *format != "ply") usage("--ascii applies to --format ply only");
  const std::optional<std::string> outPath = arguments.value("out");
  if (!outPath) usage("missing --out FILE (see 'isolux export --help')");

  const std::string& fieldPath = arguments.positional[0];
  const std::string inputs[] = {fieldPath};
  checkNotAnInput(*outPath, inputs);
  const FieldFile field = readFieldVtu(fieldPath);
  const FieldLookup lookup(field, fieldPath);
  AtomicFile guard(*outPath);  // an unwritable destination fails before the work
  const ElementMesh mesh = elementMesh(field, lookup, maxEdge, fieldPath);
  if (*format == "ply")
    writePly(*outPath, mesh, !arguments.flag("ascii"), field.irradianceUnit);
  else
    writeElementVtp(*outPath, mesh, field.irradianceUnit);
  std::printf("isolux export: %zu surface%s, %zu triangles, %zu vertices; wrote %s\n",
              field.surfaceIds.size(), field.surfaceIds.size() == 1 ? "" : "s",
              mesh.triangles.size(), mesh.positions.size(), outPath->c_str());
  return 0;
}

}  // namespace isolux
