#!/usr/bin/env bash
# Installs storesep's build dependencies from Debian 12 and builds it (idempotent: apt-get skips
# what is installed, CMake rebuilds only what changed).
#   tools/setup.sh            install, configure and build into build/
#   BUILD_DIR=dir tools/setup.sh
#   STORESEP_WERROR=1 tools/setup.sh   warnings are errors (what CI runs, .ci/run)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake
  libeigen3-dev libtbb-dev libhdf5-dev nlohmann-json3-dev
  libboost-dev libboost-math-dev libcli11-dev librandom123-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libopenblas-serial-dev  # the lattice's LU (cmake/StoresepOpenBlas.cmake); found by its own directory
  python3 python3-jsonschema python3-numpy python3-h5py python3-matplotlib python3-pandas
  chromium  # headless, for the test that renders `storesep report`'s page (tools_report_html)
  munge slurm-wlm  # the single-node Slurm cluster the cluster tests start (tests/cluster)
  openmpi-bin  # mpirun, for the test that runs a study as MPI-launched shards (sweep_cli_shards_mpirun)
)
missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if ((${#missing[@]})); then
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

build_dir=${BUILD_DIR:-build}
warnings_as_errors=OFF
[ "${STORESEP_WERROR:-0}" = 1 ] && warnings_as_errors=ON
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSTORESEP_WARNINGS_AS_ERRORS="$warnings_as_errors"
cmake --build "$build_dir" -j2
