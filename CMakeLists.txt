# voltra: a volume renderer on Vulkan compute. See README.md for the layers.
cmake_minimum_required(VERSION 3.25)
# C as well: ITK's package configuration probes HDF5 with a C compiler.
project(voltra VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VOLTRA_BUILD_TESTS "Build the test suite" ON)
option(VOLTRA_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(VOLTRA_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wno-missing-field-initializers)
if(VOLTRA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(VOLTRA_FUZZ)
  # Coverage for libFuzzer in every library the targets link; fuzz/ adds libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Vulkan REQUIRED)
find_package(glm REQUIRED)
# Debian 12's OpenImageIOConfig.cmake names /usr/include/opencv4 even without OpenCV
# installed, which fails the generate step; its pkg-config file is correct.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)
# cairo draws `voltra study`'s chart (apps/voltra/plot): anti-aliased paths, text, PNG.
pkg_check_modules(Cairo REQUIRED IMPORTED_TARGET cairo)
# FFmpeg's libraries write `voltra animate`'s MP4 (engine/io/video_writer.cpp).
pkg_check_modules(LibAV REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
# Volume formats (engine/io, docs/io.md): ITK 5 for NRRD, MetaImage, TIFF, DICOM (through
# GDCM) and MINC (through libminc2); OpenVDB; zlib and tinyxml2 for the formats voltra reads
# itself.
find_package(ITK 5 REQUIRED COMPONENTS ITKCommon ITKIOImageBase ITKIONRRD ITKIOMeta ITKIOTIFF ITKIOGDCM ITKIOMINC)
set(VOLTRA_ITK_LIBRARIES ${ITK_LIBRARIES})
# Debian ships FindOpenVDB.cmake, not a package config.
list(APPEND CMAKE_MODULE_PATH /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB)
find_package(OpenVDB REQUIRED)
find_package(ZLIB REQUIRED)
find_package(tinyxml2 REQUIRED)

include(cmake/shaders.cmake)
include(cmake/embed_text.cmake)

add_subdirectory(shaders)
add_subdirectory(engine)
add_subdirectory(apps)
if(VOLTRA_FUZZ)
  add_subdirectory(fuzz)
endif()
if(VOLTRA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
