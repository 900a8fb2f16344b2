# Sourced by the figure scripts that render with VTK's Python under a
# virtual X server (scripts/isolux_lines_figure.sh,
# scripts/paraview_screenshot.sh): the tools they need, checked once here.
# Each function exits 2 with one line naming what is missing.

# The isolux executable at $1, built.
require_isolux() {
  if [[ ! -x "$1" ]]; then
    echo "$0: $1 not found; build first (make build)" >&2
    exit 2
  fi
}

# Debian's python3 with VTK (not a pyenv one, which has no vtk module).
figure_python=/usr/bin/python3
require_vtk_python() {
  if ! "$figure_python" -c 'import vtkmodules.vtkRenderingOpenGL2' 2>/dev/null; then
    echo "$0: $figure_python has no VTK (apt-get install python3-vtk9)" >&2
    exit 2
  fi
}

# xvfb-run, installed if missing (apt-get, as root).
require_xvfb() {
  if ! command -v xvfb-run >/dev/null; then
    echo "$0: installing xvfb (for xvfb-run)" >&2
    apt-get install -y xvfb >/dev/null ||
      { apt-get update >/dev/null && apt-get install -y xvfb >/dev/null; } ||
      { echo "$0: xvfb-run not found and could not be installed (apt-get install xvfb)" >&2; exit 2; }
  fi
}
