#!/usr/bin/env bash
# Installs voltra's build and test dependencies from Debian 12's archive.
# Every package is listed with its reason in README.md "Dependencies".
set -euo pipefail

packages=(
  cmake g++ make pkg-config             # build
  libvulkan-dev mesa-vulkan-drivers     # Vulkan loader and headers (incl. Vulkan-Hpp), lavapipe
  vulkan-validationlayers               # validation in tests and with --validation
  glslang-tools                         # GLSL -> SPIR-V at build time
  libglm-dev                            # vector math shared in spirit with GLSL
  libopenimageio-dev                    # image output (PNG, EXR, TIFF)
  nlohmann-json3-dev                    # scene files and reports
  libcli11-dev                          # command line
  libgtest-dev                          # tests
  python3-numpy                         # ../shared/bench/make_volume.py, the benchmark volume
)

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
