#!/usr/bin/env bash
# KappaCVT quick start.
#   Utilities/quickstart.sh demo   install what is missing, build, run the main job
#   Utilities/quickstart.sh test   install what is missing, build, run every test
#   Utilities/quickstart.sh build  install what is missing, build
# Environment: KAPPACVT_BUILD_DIR (default build/), KAPPACVT_JOBS (default: all cores),
#   KAPPACVT_ASAN_BUILD_DIR (default build-asan/), KAPPACVT_SKIP_SANITIZED=1 (test: no
#   sanitized build).
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${KAPPACVT_BUILD_DIR:-$ROOT/build}
ASAN_BUILD=${KAPPACVT_ASAN_BUILD_DIR:-$ROOT/build-asan}
JOBS=${KAPPACVT_JOBS:-$(nproc)}
MESHES=${KAPPACVT_MESHES:-$ROOT/../shared/data/meshes}

# Debian 12 packages: toolchain, ParaView 5.11 SDK (and what its CMake config needs at
# configure time, see the README), geometry libraries, test tools.
PACKAGES=(
  build-essential cmake ninja-build pkg-config
  paraview paraview-dev python3-paraview python3-dev
  qtbase5-dev qttools5-dev libqt5svg5-dev qtxmlpatterns5-dev-tools libqt5x11extras5-dev
  mpi-default-dev mpi-default-bin
  libdouble-conversion-dev liblz4-dev liblzma-dev libexpat1-dev zlib1g-dev libfreetype-dev
  libpng-dev libjpeg-dev libtiff-dev libxml2-dev libutfcpp-dev libglew-dev libgl2ps-dev
  libx11-dev libxt-dev
  libcgal-dev libcgal-demo libgmp-dev libmpfr-dev libeigen3-dev liblbfgspp-dev
  libnanoflann-dev libboost-dev libtbb-dev
  libgtest-dev libbenchmark-dev
  xvfb xauth clang-format
)

say() { printf '\033[1m[kappacvt]\033[0m %s\n' "$*"; }

install_packages() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    return
  fi
  say "installing ${#missing[@]} missing Debian packages: ${missing[*]}"
  local sudo=""
  if [ "$(id -u)" != 0 ]; then
    if command -v sudo >/dev/null; then sudo=sudo; else
      echo "kappacvt: these packages are missing and you are not root: ${missing[*]}" >&2
      exit 1
    fi
  fi
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
}

build() {
  install_packages
  if [ ! -f "$BUILD/CMakeCache.txt" ]; then
    say "configuring into $BUILD"
    cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DKAPPACVT_SHARED_MESHES="$MESHES"
  fi
  say "building ($JOBS jobs)"
  cmake --build "$BUILD" -j "$JOBS"
}

default_meshes() {
  # The shared Toy Elk when present, else Debian's libcgal-demo elk.
  if [ -f "$MESHES/toy_elk_vmas.off" ]; then
    REF="$MESHES/toy_elk_vmas.off"
  else
    mkdir -p "$BUILD/data"
    tar -xzf /usr/share/doc/libcgal-dev/data.tar.gz -C "$BUILD/data" data/meshes/elk.off
    REF="$BUILD/data/data/meshes/elk.off"
  fi
}

demo() {
  build
  default_meshes
  local out="$BUILD/demo"
  mkdir -p "$out"
  local run=""
  [ -n "${DISPLAY:-}" ] || run="xvfb-run -a" # the picture needs an X display
  say "demo: kappa-CVT remesh of $(basename "$REF") into 2000 vertices"
  $run "$BUILD/bin/kcvt" remesh "$REF" -n 2000 -o "$out/kcvt.vtp" --png "$out/kcvt.png" | tee "$out/metrics.txt"
  say "result: $out/kcvt.vtp (open it in ParaView, colour by SegmentId), picture $out/kcvt.png,"
  say "metrics in $out/metrics.txt (errors = non-manifold faces; Homeomorphic = 1 is the goal)"
}

run_tests() {
  build
  say "running the tests"
  (cd "$BUILD" && ctest --output-on-failure -j "$JOBS")
  [ "${KAPPACVT_SKIP_SANITIZED:-0}" = 1 ] || sanitized_tests
}

# The Core library, its tests, kcvt and the fuzz test under AddressSanitizer and UBSan
# (DESIGN §17): no ParaView plugin, Python wrapping or benchmarks. Tests labelled asan-slow
# are left out there (they run in the normal build).
sanitized_tests() {
  if [ ! -f "$ASAN_BUILD/CMakeCache.txt" ]; then
    say "configuring the sanitized build into $ASAN_BUILD"
    cmake -S "$ROOT" -B "$ASAN_BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DKAPPACVT_SANITIZE=ON -DKAPPACVT_BUILD_PARAVIEW_PLUGIN=OFF -DKAPPACVT_BUILD_BENCHMARKS=OFF \
      -DKAPPACVT_WRAP_PYTHON=OFF -DKAPPACVT_SHARED_MESHES="$MESHES" \
      -DVTK_DIR=/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk
  fi
  say "building the sanitized Core tests, kcvt and the fuzz test ($JOBS jobs)"
  cmake --build "$ASAN_BUILD" -j "$JOBS" --target kcvt_sanitized_tests
  say "running the Core, CLI and fuzz tests under AddressSanitizer + UBSan"
  (cd "$ASAN_BUILD" && ctest --output-on-failure -j "$JOBS" -L 'core|cli|fuzz' -LE asan-slow)
}

case "${1:-}" in
  demo) demo ;;
  test) run_tests ;;
  build) build ;;
  *) echo "usage: $0 demo|test|build" >&2; exit 2 ;;
esac
