#!/usr/bin/env bash
# Installs the Debian packages pfmd-explorer needs and builds it into build/.
# Safe to run again: apt-get skips what is installed, CMake rebuilds only what changed.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config
  libbullet-dev        # Bullet, with its float64 (double-precision) build
  libceres-dev         # Ceres Solver (fit/)
  libopencv-dev        # OpenCV core, imgproc (vision/: the raster)
  libpng-dev           # PNG encoding of the charts (vision/png.c)
  libsqlite3-dev       # results store
  sqlite3              # to read results.sqlite by hand
  libyaml-dev          # case and study files
  libxml2-dev          # URDF robot descriptions
  nettle-dev           # SHA-256: identities of stored results
  libcjson-dev         # JSON output
  libgsl-dev           # statistics: distributions, samples, percentiles (uncertainty studies)
  libudunits2-dev      # units on the command line
  libcmocka-dev        # unit tests
  python3              # test scripts check JSON output
  clang libclang-rt-14-dev  # libFuzzer harnesses (tests/fuzz)
  valgrind             # memcheck test (tests/valgrind_sweep.sh)
  libxml2-utils        # xmllint: the charts' SVGs are valid XML (tests/cli_charts.sh)
  chromium             # headless browser test of report.html and its PDF (tests/browser_report.py)
  libopenmpi-dev openmpi-bin  # Open MPI: sweeps under mpirun on a cluster (explorer/sweep/sweep_mpi.h)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

build_type="${PFMD_BUILD_TYPE:-Release}"
cmake -S . -B "${PFMD_BUILD_DIR:-build}" -DCMAKE_BUILD_TYPE="$build_type" ${PFMD_CMAKE_ARGS:-} >/dev/null
cmake --build "${PFMD_BUILD_DIR:-build}" -j "$(nproc)"
