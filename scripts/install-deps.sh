#!/usr/bin/env bash
# Installs the Debian 12 packages igstudio needs to build, test and run, if any are missing.
# Runs apt-get as root, or through sudo.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev qt6-image-formats-plugins
  libglm-dev libgl-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libgbm1
  libgtest-dev libbenchmark-dev libfast-float-dev libstb-dev libmeshoptimizer-dev
  libtinyobjloader-dev libtinygltf-dev
  graphviz xvfb xauth xdotool imagemagick python3 ffmpeg
  clang libclang-rt-14-dev
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "igstudio: installing ${missing[*]}"
as_root=()
if [ "$(id -u)" -ne 0 ]; then
  as_root=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
