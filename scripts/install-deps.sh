#!/usr/bin/env bash
# Installs every Debian package nasgrasp needs, only when something is missing.
# Idempotent and quiet when there is nothing to do. Run as root (or with sudo available).
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake pkg-config
  # physics, robot models, meshes
  libbullet-dev libbullet-extras-dev liburdfdom-dev liburdfdom-headers-dev libassimp-dev tetgen
  # maths, images, config, CLI
  libeigen3-dev libopencv-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  # off-screen rendering: EGL + OpenGL through Mesa's llvmpipe
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri libglvnd-dev
  # the network, with a fast BLAS and an allocator that keeps its pages
  libtorch-dev libopenblas0-openmp libjemalloc2
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev bc
  # bring-your-own detector: the examples/ scripts and the tests that check them (Python
  # detectors, a PyTorch network exported to TorchScript and ONNX); about 19 MB to download
  python3-numpy python3-opencv python3-torch
  # optional: MPI for distributed search and trials
  libopenmpi-dev openmpi-bin
)
# `install-deps.sh --coverage` (make coverage) adds the coverage report's tool.
[ "${1:-}" = "--coverage" ] && PACKAGES+=(gcovr)

missing=()
for pkg in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done

[ "${#missing[@]}" -eq 0 ] && exit 0

echo "install-deps: installing ${#missing[@]} missing package(s): ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install packages" >&2; exit 1; }
  SUDO="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
