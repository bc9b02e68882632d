# voltra: a volume renderer on Vulkan compute. See README.md for the layers.
cmake_minimum_required(VERSION 3.25)
project(voltra VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VOLTRA_BUILD_TESTS "Build the test suite" ON)
option(VOLTRA_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wno-missing-field-initializers)
if(VOLTRA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Vulkan REQUIRED)
find_package(glm REQUIRED)
# Debian 12's OpenImageIOConfig.cmake names /usr/include/opencv4 even without OpenCV
# installed, which fails the generate step; its pkg-config file is correct.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

include(cmake/shaders.cmake)

add_subdirectory(shaders)
add_subdirectory(engine)
add_subdirectory(apps)
if(VOLTRA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
