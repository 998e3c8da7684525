#!/usr/bin/env bash
# installs the Debian packages amosclimb needs, then configures and builds it (Release).
# usage: scripts/setup.sh [--with-slurm] [--with-fuzz] [--with-ffmpeg] [--no-build]
#        scripts/setup.sh --configure-sanitize DIR   (the clang sanitizer build, not built)
# (as root on Debian 12; idempotent). The packages the build needs come first; the rest (the
# plot and test tools, the options') install while it compiles.
set -euo pipefail
cd "$(dirname "$0")/.."

build_packages=(cmake ninja-build g++ make pkg-config libode-dev libeigen3-dev liburdfdom-dev
  libtinyxml-dev libyaml-cpp-dev libosmesa6-dev libgtest-dev libcli11-dev nlohmann-json3-dev
  libfmt-dev libpng-dev libdeflate-dev libmujoco-dev python3 python3-dev python3-pybind11)
run_packages=(liburdfdom-tools python3-matplotlib python3-pytest python3-pandas)
build=true
sanitize_dir=""
while (($#)); do
  case $1 in
    --with-slurm) run_packages+=(slurmctld slurmd slurm-client munge) ;;
    --with-fuzz) run_packages+=(clang lld libclang-rt-14-dev) ;;
    --with-ffmpeg) run_packages+=(ffmpeg) ;;
    --no-build) build=false ;;
    --configure-sanitize) sanitize_dir=${2:?--configure-sanitize needs a directory}; shift ;;
    *) echo "setup.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done

# ninja for a new build directory (its scheduling keeps both cores busy, and it skips make's
# per-directory dependency scans: about 15 % less CPU); an existing one keeps its generator
generator() {
  [[ -e $1/CMakeCache.txt ]] || echo "-GNinja"
}

# installs whichever of the named packages are missing
install() {
  local missing=() p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  ((${#missing[@]})) || return 0
  export DEBIAN_FRONTEND=noninteractive
  [[ -n "$(find /var/lib/apt/lists -maxdepth 1 -name '*Packages*' -mmin -60 2>/dev/null)" ]] ||
    apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
}

# the sanitizer build: clang with address and undefined-behaviour sanitizers and libfuzzer's
# instrumentation; it holds the fuzz targets and the suite less its long tests and benchmarks.
# -O1 and line tables (file:line in every report, no variable info): a fifth less CPU than
# RelWithDebInfo's -O2 -g, and its tests run as fast
if [[ -n $sanitize_dir ]]; then
  install "${build_packages[@]}" clang lld libclang-rt-14-dev
  cmake -S . -B "$sanitize_dir" $(generator "$sanitize_dir") -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" \
    -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_UNITY_BUILD=ON -DAMOSCLIMB_FUZZ=ON \
    -DAMOSCLIMB_SLOW_TESTS=OFF -DAMOSCLIMB_PYTHON_PACKAGE=OFF ${AMOSCLIMB_CMAKE_ARGS:-} >/dev/null
  exit 0
fi

install "${build_packages[@]}"
if ! $build; then
  install "${run_packages[@]}"
  exit 0
fi
# unity build: each target's sources compiled in batches, about half the CPU of file by file
cmake -S . -B build $(generator build) -DCMAKE_BUILD_TYPE=Release -DCMAKE_UNITY_BUILD=ON \
  ${AMOSCLIMB_CMAKE_ARGS:-}
cmake --build build -j "$(nproc)" &
compile=$!
trap 'kill "$compile" 2>/dev/null || true' EXIT
install "${run_packages[@]}"
wait "$compile"
trap - EXIT
