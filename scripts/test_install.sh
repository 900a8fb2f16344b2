#!/usr/bin/env bash
# isolux as others get it: installs a build into a temporary prefix, builds
# the consumer example (examples/element_meshing) against the installed
# CMake package outside the source tree and runs it, imports the installed
# Python module; then the same from the Debian packages (cpack, unpacked
# with dpkg -x into a temporary root). Run by ctest (install.package).
#
# Usage: scripts/test_install.sh BUILD_DIR [--no-deb]
set -euo pipefail

build=$(cd "$1" && pwd)
source=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scene="$source/data/scenes/occluded_box.json"
python=/usr/bin/python3

fail() {
  echo "test_install: $*" >&2
  exit 1
}

# The example built against PREFIX and run; the Python module imported
# from PYTHONPATH alone (not the build tree).
check_prefix() {
  local prefix=$1 name=$2
  [ -f "$prefix/include/isolux/isolux.h" ] || fail "$name: no include/isolux/isolux.h"
  if grep -rEn '#include *[<"](CGAL|embree|vtk|Imf|OpenEXR|tbb)' "$prefix/include/isolux"; then
    fail "$name: a public header includes a dependency's header"
  fi
  cmake -S "$source/examples/element_meshing" -B "$work/$name-example" -G Ninja \
    -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >"$work/$name-configure.log" ||
    { cat "$work/$name-configure.log"; fail "$name: the example does not configure"; }
  cmake --build "$work/$name-example" >"$work/$name-build.log" ||
    { cat "$work/$name-build.log"; fail "$name: the example does not build"; }
  local out
  out=$("$work/$name-example/element_meshing" "$scene" 0.1) || fail "$name: the example failed"
  echo "$out" | grep -q "^floor .* elements (.* in shadow)" || fail "$name: unexpected output: $out"
  echo "$out" | grep -q "^isolux 0\.1\.0: worst relative bound" || fail "$name: unexpected output: $out"
  local site
  site=$(ls -d "$prefix"/lib/python3.*/dist-packages) || fail "$name: no lib/python3.X/dist-packages"
  (cd "$work" && PYTHONPATH="$site" "$python" -c "
import isolux, numpy as np
assert isolux.__file__.startswith('$site'), isolux.__file__
s = isolux.Scene.read('$scene')
e = isolux.irradiance(s, np.array([[1.0, 1.0, 0.0]]), np.array([[0.0, 0.0, 1.0]]))
assert e.shape == (1,) and e[0] > 0, e
") || fail "$name: the installed Python module does not work"
  echo "test_install: $name: example built and run, Python module imported"
}

cmake --install "$build" --prefix "$work/prefix" >/dev/null
[ -x "$work/prefix/bin/isolux" ] || fail "prefix: no bin/isolux"
check_prefix "$work/prefix" prefix

if [ "${2:-}" != --no-deb ]; then
  (cd "$build" && cpack -G DEB >"$work/cpack.log" 2>&1) || { cat "$work/cpack.log"; fail "cpack failed"; }
  mkdir -p "$work/root"
  for name in libisolux libisolux-dev isolux python3-isolux; do
    deb=$(ls "$build"/packages/${name}_*.deb 2>/dev/null | head -1)
    [ -n "$deb" ] || fail "no package $name in $build/packages"
    dpkg -x "$deb" "$work/root"
  done
  dpkg-deb -f "$(ls "$build"/packages/libisolux-dev_*.deb)" Depends | grep -q libisolux ||
    fail "libisolux-dev does not depend on libisolux"
  [ -x "$work/root/usr/bin/isolux" ] || fail "deb: no /usr/bin/isolux"
  check_prefix "$work/root/usr" deb
fi
