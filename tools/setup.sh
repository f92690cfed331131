#!/usr/bin/env bash
# Installs what morgana's build, tests and tools need from Debian's packages.
# Idempotent: runs apt-get update/install only when a package is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  mesa-vulkan-drivers libvulkan-dev vulkan-validationlayers vulkan-tools glslang-tools
  libglm-dev libglfw3-dev libimgui-dev libopenimageio-dev openimageio-tools libgtest-dev
  libcli11-dev nlohmann-json3-dev libfftw3-dev libkissfft-dev
  xvfb xauth python3 python3-matplotlib
  clang libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

cmd="apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "setup: missing packages: ${missing[*]}" >&2
  echo "setup: run this as root, then run this script again:" >&2
  echo "  sudo sh -c '$cmd'" >&2
  exit 1
fi
echo "setup: installing ${missing[*]}"
apt-get update -q
DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
