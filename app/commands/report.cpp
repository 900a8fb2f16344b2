// `isolux report DIR [--out REPORT.html]`: a solve's results as one
// self-contained, printable HTML page (io/html_report.h). See docs/cli.md.
#include <cstdio>
#include <filesystem>
#include <optional>

#include "app/arguments.h"
#include "app/commands/commands.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/html_report.h"

namespace isolux {

namespace {

constexpr const char* kHelp =
    R"(Usage: isolux report DIR [--out REPORT.html]

One self-contained HTML page of the solve in DIR (written by 'isolux solve
... --out DIR'): the scene and how it was solved (DIR/report.json); for
each calculation surface its EN 12464-1 statistics, the certified minimum
over the whole area, the scene's requirements on it with their verdicts,
and its plan (DIR/calculation.json, DIR/calculation-K.png); the camera
view if the solve rendered one (DIR/view.png). Images are embedded, so the
page opens anywhere as one file, and it prints one surface per page.

  DIR              a solve's output directory
  --out REPORT.html
                   the page, written atomically (default DIR/report.html)
  -h, --help       show this help

Exit status: 0 on success, 2 for bad input or usage (nothing written), 1
for an internal error.
)";

constexpr OptionSpec kOptions[] = {{"out", true}};

}  // namespace

int runReport(std::span<const std::string> args) {
  const Arguments arguments = parseArguments(args, kOptions, "report");
  if (printedHelp(arguments, kHelp)) return 0;
  onePositional(arguments, "report", "DIR");
  const std::string& dir = arguments.positional[0];
  if (!std::filesystem::is_directory(dir))
    throw InputError(dir, "", "not a directory (a solve's --out DIR)");
  const std::string out =
      arguments.value("out").value_or((std::filesystem::path(dir) / "report.html").string());
  const std::string page = solveReportHtml(dir);
  writeFileAtomically(out, page);
  std::printf("isolux report: wrote %s\n", out.c_str());
  return 0;
}

}  // namespace isolux
