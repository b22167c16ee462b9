#!/usr/bin/env bash
# Installs the Debian 12 packages Speculum builds, tests and benchmarks with.
# Run as root on Debian 12 (bookworm). Installs only what is missing.
set -euo pipefail

packages=(
  # toolchain
  g++ cmake ninja-build pkg-config git
  # GL: loader, EGL headless, Mesa llvmpipe, shader validator
  libepoxy-dev libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri mesa-utils glslang-tools
  # window, UI, math, images
  libglfw3-dev libimgui-dev libglm-dev libstb-dev
  # model formats, JSON, command line
  libtinygltf-dev libtinyobjloader-dev nlohmann-json3-dev libcli11-dev
  # the reference ray tracer: rays, parallel tiles, OpenEXR output
  libembree-dev libtbb-dev libtinyexr-dev
  # vertex-cache and overdraw order for the meshes the GPU draws
  libmeshoptimizer-dev
  # tests and benchmarks; real model files (glTF-Asset-Generator's primitive modes) for the import tests
  libgtest-dev libgmock-dev libbenchmark-dev assimp-testmodels
  # the independent tracer the reference tracer is timed against (benchmarks/povray)
  povray
  # fuzzing (scripts/fuzz.sh): clang with libFuzzer and the sanitizer runtimes
  clang libclang-rt-14-dev
  # viewer under a virtual display
  xvfb xauth x11-utils
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  if [[ $(id -u) -ne 0 ]]; then
    echo "install-deps: missing packages: ${missing[*]}; run as root (or with sudo)" >&2
    exit 1
  fi
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
