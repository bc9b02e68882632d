#include "io/nifti_header.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/error.hpp"

namespace voltra::io {
namespace {

class Fields {
 public:
  Fields(std::span<const std::byte> bytes, bool swapped) : bytes_(bytes), swapped_(swapped) {}
  template <typename T>
  T at(std::size_t offset) const {
    if (offset + sizeof(T) > bytes_.size()) fail("the header is truncated");
    std::byte raw[sizeof(T)];
    std::memcpy(raw, bytes_.data() + offset, sizeof(T));
    if (swapped_) std::reverse(raw, raw + sizeof(T));
    T value;
    std::memcpy(&value, raw, sizeof(T));
    return value;
  }
  std::string text(std::size_t offset, std::size_t length) const {
    if (offset + length > bytes_.size()) fail("the header is truncated");
    std::string out(reinterpret_cast<const char*>(bytes_.data() + offset), length);
    out.resize(std::strlen(out.c_str()));
    return out;
  }

 private:
  std::span<const std::byte> bytes_;
  bool swapped_;
};

int32_t sizeofHeader(std::span<const std::byte> bytes, bool swapped) { return Fields(bytes, swapped).at<int32_t>(0); }

}  // namespace

NiftiHeader parseNiftiHeader(std::span<const std::byte> bytes) {
  if (bytes.size() < 4) fail("too short for a NIfTI header");
  NiftiHeader h;
  const int32_t size = sizeofHeader(bytes, false);
  if (size == 348 || size == 540) {
    h.swapped = false;
  } else if (sizeofHeader(bytes, true) == 348 || sizeofHeader(bytes, true) == 540) {
    h.swapped = true;
  } else {
    fail("not a NIfTI file (sizeof_hdr is ", size, ", not 348 or 540)");
  }
  const Fields f(bytes, h.swapped);
  h.version = f.at<int32_t>(0) == 348 ? 1 : 2;
  if (h.version == 1) {
    const std::string magic = f.text(344, 4);
    if (magic != "n+1" && magic != "ni1") fail("NIfTI-1 magic is \"", magic, "\", not \"n+1\" or \"ni1\"");
    h.singleFile = magic == "n+1";
    for (int i = 0; i < 8; ++i) h.dim[i] = f.at<int16_t>(40 + 2 * i);
    h.datatype = f.at<int16_t>(70);
    for (int i = 0; i < 8; ++i) h.pixdim[i] = f.at<float>(76 + 4 * i);
    const double offset = f.at<float>(108);
    if (!(offset >= 0.0) || offset > 1e15) fail("vox_offset ", offset, " is not a valid byte offset");
    h.voxOffset = std::uint64_t(offset);
    h.sclSlope = f.at<float>(112);
    h.sclInter = f.at<float>(116);
    h.description = f.text(148, 80);
    h.qformCode = f.at<int16_t>(252);
    h.sformCode = f.at<int16_t>(254);
    h.quaternB = f.at<float>(256);
    h.quaternC = f.at<float>(260);
    h.quaternD = f.at<float>(264);
    h.qoffset = {f.at<float>(268), f.at<float>(272), f.at<float>(276)};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) h.srow[r][c] = f.at<float>(280 + 16 * r + 4 * c);
    }
  } else {
    const std::string magic = f.text(4, 4);
    if (magic.substr(0, 3) != "n+2" && magic.substr(0, 3) != "ni2")
      fail("NIfTI-2 magic is \"", magic, "\", not \"n+2\" or \"ni2\"");
    h.singleFile = magic[1] == '+';
    h.datatype = f.at<int16_t>(12);
    for (int i = 0; i < 8; ++i) h.dim[i] = f.at<int64_t>(16 + 8 * i);
    for (int i = 0; i < 8; ++i) h.pixdim[i] = f.at<double>(104 + 8 * i);
    const int64_t offset = f.at<int64_t>(168);
    if (offset < 0) fail("vox_offset ", offset, " is negative");
    h.voxOffset = std::uint64_t(offset);
    h.sclSlope = f.at<double>(176);
    h.sclInter = f.at<double>(184);
    h.description = f.text(240, 80);
    h.qformCode = f.at<int32_t>(344);
    h.sformCode = f.at<int32_t>(348);
    h.quaternB = f.at<double>(352);
    h.quaternC = f.at<double>(360);
    h.quaternD = f.at<double>(368);
    h.qoffset = {f.at<double>(376), f.at<double>(384), f.at<double>(392)};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) h.srow[r][c] = f.at<double>(400 + 32 * r + 8 * c);
    }
  }
  if (h.dim[0] < 1 || h.dim[0] > 7) fail("dim[0] is ", h.dim[0], " (the number of dimensions must be 1 to 7)");
  // Unused dimensions must be 1 for the sizes to multiply; dim[i] <= 0 beyond dim[0] means 1.
  for (int i = int(h.dim[0]) + 1; i < 8; ++i) h.dim[i] = 1;
  return h;
}

NiftiSample niftiSample(const NiftiHeader& header) {
  switch (header.datatype) {
    case 2: return {SampleType::kUint8, 1};
    case 4: return {SampleType::kInt16, 1};
    case 8: return {SampleType::kInt32, 1};
    case 16: return {SampleType::kFloat32, 1};
    case 64: return {SampleType::kFloat64, 1};
    case 128: return {SampleType::kUint8, 3};  // RGB24
    case 256: return {SampleType::kInt8, 1};
    case 512: return {SampleType::kUint16, 1};
    case 768: return {SampleType::kUint32, 1};
    case 2304: return {SampleType::kUint8, 4};  // RGBA32
    case 1024: fail("voxel type int64 (datatype 1024) is not supported");
    case 1280: fail("voxel type uint64 (datatype 1280) is not supported");
    case 32:
    case 1792:
    case 2048: fail("complex voxels (datatype ", header.datatype, ") are not supported");
    default: fail("unknown NIfTI datatype ", header.datatype);
  }
}

NiftiGeometry niftiGeometry(const NiftiHeader& h) {
  NiftiGeometry g;
  glm::dmat3 ras(1.0);
  glm::dvec3 offset(0.0);
  if (h.sformCode > 0) {
    for (int c = 0; c < 3; ++c) {
      for (int r = 0; r < 3; ++r) ras[c][r] = h.srow[r][c];
    }
    offset = {h.srow[0][3], h.srow[1][3], h.srow[2][3]};
    g.source = "sform";
  } else if (h.qformCode > 0) {
    // nifti1.h: the rotation from the quaternion (b, c, d), a = sqrt(1 - b^2 - c^2 - d^2),
    // and qfac = pixdim[0] (+-1) flipping the third axis.
    double b = h.quaternB, c = h.quaternC, d = h.quaternD;
    double a = 1.0 - (b * b + c * c + d * d);
    if (a < 1e-7) {
      a = 1.0 / std::sqrt(b * b + c * c + d * d);
      b *= a, c *= a, d *= a;
      a = 0.0;
    } else {
      a = std::sqrt(a);
    }
    const glm::dmat3 rotation(glm::dvec3(a * a + b * b - c * c - d * d, 2 * (b * c + a * d), 2 * (b * d - a * c)),
                              glm::dvec3(2 * (b * c - a * d), a * a + c * c - b * b - d * d, 2 * (c * d + a * b)),
                              glm::dvec3(2 * (b * d + a * c), 2 * (c * d - a * b), a * a + d * d - c * c - b * b));
    const double qfac = h.pixdim[0] < 0.0 ? -1.0 : 1.0;
    const glm::dvec3 scale(std::abs(h.pixdim[1]), std::abs(h.pixdim[2]), qfac * std::abs(h.pixdim[3]));
    ras = rotation * glm::dmat3(glm::dvec3(scale.x, 0, 0), glm::dvec3(0, scale.y, 0), glm::dvec3(0, 0, scale.z));
    offset = h.qoffset;
    g.source = "qform";
  } else {
    ras = glm::dmat3(glm::dvec3(std::abs(h.pixdim[1]), 0, 0), glm::dvec3(0, std::abs(h.pixdim[2]), 0),
                     glm::dvec3(0, 0, std::abs(h.pixdim[3])));
    g.source = "pixdim";
  }
  // RAS -> LPS: negate the x and y rows.
  const glm::dmat3 flip(glm::dvec3(-1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1));
  g.matrix = flip * ras;
  g.centre0 = flip * offset;
  return g;
}

std::optional<glm::dvec2> niftiRescale(const NiftiHeader& h) {
  if (h.sclSlope == 0.0 || !std::isfinite(h.sclSlope) || !std::isfinite(h.sclInter)) return std::nullopt;
  if (h.sclSlope == 1.0 && h.sclInter == 0.0) return std::nullopt;
  return glm::dvec2(h.sclSlope, h.sclInter);
}

}  // namespace voltra::io
