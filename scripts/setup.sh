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
  libcairo2-dev                         # voltra study's chart and the histogram charts: anti-aliased lines, text
  libavcodec-dev libavformat-dev        # voltra animate's MP4: FFmpeg's encoders (H.264 through libx264) and muxer
  libswscale-dev libavutil-dev          # the RGBA -> YUV 4:2:0 conversion, and the libraries' common utilities
  nlohmann-json3-dev                    # scene files and reports
  libcli11-dev                          # command line
  libgtest-dev                          # tests
  python3-numpy                         # ../shared/bench/make_volume.py, the benchmark volume
  libinsighttoolkit5-dev                # volume files: ITK 5 reads NRRD, MetaImage, TIFF, DICOM (GDCM), MINC (libminc)
  libminc-dev libhdf5-dev               # libminc2 and its HDF5 headers: the I/O tests write MINC2 files with it
  libgdcm-tools                         # GDCM's tools: ITK's CMake config warns without them; gdcmdump inspects DICOM
  libopenvdb-dev                        # OpenVDB grids (.vdb)
  libboost-iostreams-dev                # needed by Debian's FindOpenVDB.cmake
  libtinyxml2-dev                       # the XML of VTK .vti and Voreen .vvd headers
  zlib1g-dev                            # gzip/zlib streams: NIfTI, MGH, MetaImage, vtk.js, VTK XML, NRRD checks
  clang libclang-rt-14-dev libomp-dev   # scripts/fuzz.sh: libFuzzer, its sanitizer runtimes, OpenMP for clang
  clang-format                          # scripts/format.sh; the suite checks that C++ sources are formatted
  libglfw3-dev                          # voltra view: the window, its input and its Vulkan surface
  libimgui-dev libstb-dev               # voltra view: Dear ImGui 1.86 panels (its backends are built from the package's sources)
  xvfb xauth                            # the viewer's test runs it under xvfb-run; so do the VTK peers' renders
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
