// NIfTI-1 and NIfTI-2 headers (the fixed binary layouts of nifti1.h and nifti2.h), read by
// voltra itself: ITK 5.2 reads no NIfTI-2, replaces a sheared sform by the qform and
// accepts a truncated .nii.gz without a word. Geometry follows the standard: the sform
// when sform_code > 0, else the qform when qform_code > 0, else pixdim alone.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include <glm/glm.hpp>

#include "io/sample_type.hpp"

namespace voltra::io {

struct NiftiHeader {
  int version = 1;         // 1 or 2
  bool swapped = false;    // written on a big-endian machine
  bool singleFile = true;  // "n+1"/"n+2"; false: "ni1"/"ni2", voxels in the .img file
  std::array<std::int64_t, 8> dim{};
  int datatype = 0;
  std::array<double, 8> pixdim{};
  std::uint64_t voxOffset = 0;
  double sclSlope = 0.0, sclInter = 0.0;
  int qformCode = 0, sformCode = 0;
  double quaternB = 0, quaternC = 0, quaternD = 0;
  glm::dvec3 qoffset{0.0};
  std::array<std::array<double, 4>, 3> srow{};
  std::string description;
};

// Bytes a header needs: 348 (NIfTI-1) or 540 (NIfTI-2); readers pass at least the first 4.
constexpr std::size_t kNiftiMaxHeaderBytes = 540;

// Throws an Error (without the file name: the caller adds it) for anything that is not a
// NIfTI header or is inconsistent with itself.
NiftiHeader parseNiftiHeader(std::span<const std::byte> bytes);

// The datatype as voltra samples: type and interleaved components (3 for RGB24).
struct NiftiSample {
  SampleType type;
  int components;
};
NiftiSample niftiSample(const NiftiHeader& header);

// Voxel index -> world (LPS, like ITK and DICOM: NIfTI's RAS with x and y negated) as a
// 3x3 matrix and the world position of voxel 0's centre.
struct NiftiGeometry {
  glm::dmat3 matrix{1.0};
  glm::dvec3 centre0{0.0};
  std::string source;  // "sform", "qform" or "pixdim"
};
NiftiGeometry niftiGeometry(const NiftiHeader& header);

// Scaling to apply, or nothing for slope 0 (NIfTI's "no scaling"), 1/0 and non-finite values.
std::optional<glm::dvec2> niftiRescale(const NiftiHeader& header);

}  // namespace voltra::io
