#!/usr/bin/env bash
# Installs the Debian packages Motor needs, and nothing when they are all there.
# Every Makefile target runs this first, so a fresh Debian 12 machine needs no manual step.
set -euo pipefail

packages=(
  cmake g++ make pkg-config      # the build
  ccache                         # make mutants: a file written back compiles from the cache
  libtinyobjloader-dev           # OBJ parsing (chapter 01)
  libstb-dev                     # PNG out (stb_image_write) and texture in (stb_image)
  libglm-dev                     # vectors and matrices
  nlohmann-json3-dev             # scene files (chapter 08)
  libcli11-dev                   # the programs' options and --help
  libgtest-dev libgmock-dev      # graded suites
  libbenchmark-dev               # micro-benchmarks
  libsdl2-dev                    # chapter 08's window (--window, make view; optional at build time)
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri  # gl-reference: Mesa's llvmpipe, the gl tests and the bench's peer
  xvfb xdotool imagemagick python3  # the window's test (ctest -L gui) and Fig. 7's screenshot
)
# Extra tools for `make report` (libjs-mathjax: formulas without a network; doxygen-awesome-css:
# its look; chromium: the headless check of tests/report/) and `make fuzz` (clang with
# libFuzzer); pass --all to include.
if [[ "${1:-}" == "--all" ]]; then
  packages+=(doxygen graphviz libjs-mathjax doxygen-awesome-css chromium clang libclang-rt-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "setup: installing ${missing[*]}"
sudo=""
[[ $(id -u) -ne 0 ]] && sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
# Try without refreshing the lists first: it is quick when they are recent enough.
$sudo apt-get install -y -qq "${missing[@]}" >/dev/null 2>&1 || {
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq "${missing[@]}"
}
