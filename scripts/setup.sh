#!/usr/bin/env bash
# installs the Debian packages amosclimb needs, then configures and builds it (Release).
# usage: scripts/setup.sh [--with-slurm] [--with-fuzz] [--with-ffmpeg] [--no-build]
# (as root on Debian 12; idempotent)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake g++ make pkg-config libode-dev libeigen3-dev liburdfdom-dev liburdfdom-tools
  libtinyxml-dev libyaml-cpp-dev libosmesa6-dev libgtest-dev libcli11-dev nlohmann-json3-dev
  libfmt-dev libpng-dev libdeflate-dev libmujoco-dev python3 python3-matplotlib
  python3-dev python3-pybind11 python3-pytest python3-pandas)
for option in "$@"; do
  case $option in
    --with-slurm) packages+=(slurmctld slurmd slurm-client munge) ;;
    --with-fuzz) packages+=(clang libclang-rt-14-dev) ;;
    --with-ffmpeg) packages+=(ffmpeg) ;;
    --no-build) ;;
    *) echo "setup.sh: unknown option $option" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

[[ " $* " == *" --no-build "* ]] && exit 0
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release ${AMOSCLIMB_CMAKE_ARGS:-}
cmake --build build -j "$(nproc)"
