#include "io/vti_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include <tinyxml2.h>

#include "core/error.hpp"
#include "io/base64.hpp"
#include "io/byte_stream.hpp"
#include "io/volume_limits.hpp"

namespace voltra::io {
namespace {

using tinyxml2::XMLElement;

std::vector<double> numbers(const char* text, std::size_t count, const char* what) {
  std::vector<double> values;
  std::istringstream in(text ? text : "");
  in.imbue(std::locale::classic());
  double v;
  while (in >> v) values.push_back(v);
  if (values.size() != count) fail(what, ": expected ", count, " numbers, got \"", text ? text : "", "\"");
  for (double value : values) {
    if (!std::isfinite(value)) fail(what, ": numbers must be finite");
  }
  return values;
}

std::optional<SampleType> vtkType(std::string_view name) {
  if (name == "UInt8" || name == "unsigned_char") return SampleType::kUint8;
  if (name == "Int8" || name == "char") return SampleType::kInt8;
  if (name == "UInt16") return SampleType::kUint16;
  if (name == "Int16") return SampleType::kInt16;
  if (name == "UInt32") return SampleType::kUint32;
  if (name == "Int32") return SampleType::kInt32;
  if (name == "Float32") return SampleType::kFloat32;
  if (name == "Float64") return SampleType::kFloat64;
  return std::nullopt;
}

std::uint64_t headerValue(const std::vector<std::byte>& bytes, std::size_t index, const VtiDocument& d) {
  const std::size_t size = d.header64 ? 8 : 4;
  if ((index + 1) * size > bytes.size()) fail("the array's block header is truncated");
  std::byte raw[8] = {};
  std::memcpy(raw, bytes.data() + index * size, size);
  if (d.bigEndian) std::reverse(raw, raw + size);
  if (d.header64) {
    std::uint64_t v;
    std::memcpy(&v, raw, 8);
    return v;
  }
  std::uint32_t v;
  std::memcpy(&v, raw, 4);
  return v;
}

// Header + data bytes, whatever the format: inline base64 or appended raw from the offset.
std::vector<std::byte> encodedBytes(const VtiDocument& d, std::uint64_t expectedBytes) {
  if (d.format == "binary") return decodeBase64(d.text);
  // Appended raw: only the array's own bytes (header + data) are copied.
  if (d.appendedOffset > d.appended.size())
    fail("the appended data offset ", d.appendedOffset, " is past the end of the file");
  const std::string_view rest = d.appended.substr(std::size_t(d.appendedOffset));
  std::vector<std::byte> header(rest.size() < 8 ? rest.size() : 8);
  std::memcpy(header.data(), rest.data(), header.size());
  std::uint64_t length = 0;
  if (!d.compressed) {
    length = (d.header64 ? 8 : 4) + std::min<std::uint64_t>(headerValue(header, 0, d), expectedBytes);
  } else {
    // [nblocks, blocksize, lastsize, csize...]: the header gives the length.
    const std::size_t unit = d.header64 ? 8 : 4;
    const std::uint64_t blocks = headerValue(header, 0, d);
    if (blocks > rest.size() / unit) fail("the appended block count ", blocks, " does not fit the file");
    std::vector<std::byte> full((3 + blocks) * unit);
    if (full.size() > rest.size()) fail("the appended block header is truncated");
    std::memcpy(full.data(), rest.data(), full.size());
    length = full.size();
    for (std::uint64_t b = 0; b < blocks; ++b) length += headerValue(full, 3 + b, d);
  }
  if (length > rest.size())
    fail("the appended array needs ", length, " bytes, but the file has ", rest.size(), " after its offset");
  std::vector<std::byte> out(length);
  std::memcpy(out.data(), rest.data(), length);
  return out;
}

void parseAscii(const VtiDocument& d, std::vector<std::byte>& out, std::uint64_t expectedBytes) {
  const std::size_t size = sampleSize(d.type);
  const std::uint64_t count = expectedBytes / size;
  out.resize(expectedBytes);
  const char* p = d.text.data();
  const char* end = p + d.text.size();
  for (std::uint64_t i = 0; i < count; ++i) {
    while (p < end && std::isspace(static_cast<unsigned char>(*p))) ++p;
    double value = 0.0;
    const auto result = std::from_chars(p, end, value);
    if (result.ec != std::errc()) fail("ascii data: value ", i, " of ", count, " is missing or not a number");
    p = result.ptr;
    // NaN and Inf are float values (sanitized later); an integer array cannot hold them.
    if (!std::isfinite(value) && d.type != SampleType::kFloat32 && d.type != SampleType::kFloat64) {
      fail("ascii data: value ", i, " is not finite in an integer array");
    }
    std::byte* target = out.data() + i * size;
    switch (d.type) {
      case SampleType::kUint8: {
        auto v = saturateTo<uint8_t>(value);
        std::memcpy(target, &v, 1);
        break;
      }
      case SampleType::kInt8: {
        auto v = int8_t(std::clamp(std::nearbyint(value), -128.0, 127.0));
        std::memcpy(target, &v, 1);
        break;
      }
      case SampleType::kUint16: {
        auto v = saturateTo<uint16_t>(value);
        std::memcpy(target, &v, 2);
        break;
      }
      case SampleType::kInt16: {
        auto v = saturateTo<int16_t>(value);
        std::memcpy(target, &v, 2);
        break;
      }
      case SampleType::kUint32: {
        auto v = uint32_t(std::clamp(std::nearbyint(value), 0.0, 4294967295.0));
        std::memcpy(target, &v, 4);
        break;
      }
      case SampleType::kInt32: {
        auto v = int32_t(std::clamp(std::nearbyint(value), -2147483648.0, 2147483647.0));
        std::memcpy(target, &v, 4);
        break;
      }
      case SampleType::kFloat32: {
        auto v = float(value);
        std::memcpy(target, &v, 4);
        break;
      }
      case SampleType::kFloat64: std::memcpy(target, &value, 8); break;
    }
  }
}

}  // namespace

VtiDocument parseVti(std::string_view file) {
  VtiDocument d;
  // Appended raw data is binary, which no XML parser takes: parse the XML before it and
  // close the root element by hand.
  std::string xml;
  const std::size_t appendedTag = file.find("<AppendedData");
  if (appendedTag != std::string_view::npos) {
    const std::size_t tagEnd = file.find('>', appendedTag);
    if (tagEnd == std::string_view::npos) fail("the AppendedData tag is not closed");
    const std::size_t underscore = file.find('_', tagEnd);
    if (underscore == std::string_view::npos) fail("AppendedData has no '_' marker before its data");
    d.appended = file.substr(underscore + 1);
    const std::string tag(file.substr(appendedTag, tagEnd - appendedTag));
    if (tag.find("encoding=\"base64\"") != std::string::npos)
      fail("appended base64 data is not supported (use binary or raw appended)");
    xml = std::string(file.substr(0, appendedTag)) + "</VTKFile>";
  } else {
    xml = std::string(file);
  }
  tinyxml2::XMLDocument document;
  if (document.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    fail("not valid XML: ", document.ErrorStr() ? document.ErrorStr() : "parse error");
  }
  const XMLElement* root = document.FirstChildElement("VTKFile");
  if (!root) fail("no VTKFile element");
  const char* type = root->Attribute("type");
  if (!type || std::string_view(type) != "ImageData")
    fail("VTKFile type is \"", type ? type : "", "\", not \"ImageData\"");
  const char* order = root->Attribute("byte_order");
  d.bigEndian = order && std::string_view(order) == "BigEndian";
  const char* headerType = root->Attribute("header_type");
  if (headerType && std::string_view(headerType) != "UInt32" && std::string_view(headerType) != "UInt64") {
    fail("header_type \"", headerType, "\" is not UInt32 or UInt64");
  }
  d.header64 = headerType && std::string_view(headerType) == "UInt64";
  if (const char* compressor = root->Attribute("compressor")) {
    if (std::string_view(compressor) != "vtkZLibDataCompressor")
      fail("compressor ", compressor, " is not supported (zlib is)");
    d.compressed = true;
  }
  const XMLElement* image = root->FirstChildElement("ImageData");
  if (!image) fail("no ImageData element");
  const auto extent = numbers(image->Attribute("WholeExtent"), 6, "WholeExtent");
  for (int i = 0; i < 6; ++i) {
    if (std::abs(extent[i]) > 2147483647.0 || extent[i] != std::floor(extent[i])) fail("WholeExtent: not integers");
    d.extent[i] = std::int64_t(extent[i]);
  }
  if (const char* origin = image->Attribute("Origin")) {
    const auto o = numbers(origin, 3, "Origin");
    d.origin = {o[0], o[1], o[2]};
  }
  if (const char* spacing = image->Attribute("Spacing")) {
    const auto s = numbers(spacing, 3, "Spacing");
    d.spacing = {s[0], s[1], s[2]};
  }
  if (const char* direction = image->Attribute("Direction")) {
    const auto m = numbers(direction, 9, "Direction");  // row-major; columns are the axes
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) d.direction[c][r] = m[3 * r + c];
    }
  }
  const XMLElement* piece = image->FirstChildElement("Piece");
  if (!piece) fail("no Piece element");
  if (piece->NextSiblingElement("Piece")) fail("files with several pieces are not supported");
  if (const char* pieceExtent = piece->Attribute("Extent")) {
    const auto e = numbers(pieceExtent, 6, "Piece Extent");
    for (int i = 0; i < 6; ++i) {
      if (e[i] != extent[i]) fail("the piece does not cover the whole extent");
    }
  }
  const XMLElement* pointData = piece->FirstChildElement("PointData");
  if (!pointData || !pointData->FirstChildElement("DataArray")) {
    fail(piece->FirstChildElement("CellData") ? "cell data is not supported (voltra reads point data)"
                                              : "no PointData array");
  }
  const XMLElement* array = pointData->FirstChildElement("DataArray");
  if (const char* scalars = pointData->Attribute("Scalars")) {
    for (const XMLElement* a = array; a; a = a->NextSiblingElement("DataArray")) {
      if (a->Attribute("Name", scalars)) {
        array = a;
        break;
      }
    }
  }
  d.arrayName = array->Attribute("Name") ? array->Attribute("Name") : "";
  const char* arrayType = array->Attribute("type");
  const auto sample = vtkType(arrayType ? arrayType : "");
  if (!sample) fail("array type \"", arrayType ? arrayType : "", "\" is not supported");
  d.type = *sample;
  d.components = array->IntAttribute("NumberOfComponents", 1);
  if (d.components < 1 || d.components > 64) fail("NumberOfComponents ", d.components, " is out of range");
  d.format = array->Attribute("format") ? array->Attribute("format") : "";
  if (d.format == "appended") {
    const int64_t offset = array->Int64Attribute("offset", -1);
    if (offset < 0) fail("an appended array without a valid offset");
    if (appendedTag == std::string_view::npos) fail("an appended array, but no AppendedData element");
    d.appendedOffset = std::uint64_t(offset);
  } else if (d.format == "binary" || d.format == "ascii") {
    d.text = array->GetText() ? array->GetText() : "";
  } else {
    fail("array format \"", d.format, "\" is not binary, ascii or appended");
  }
  return d;
}

std::vector<std::byte> vtiArrayBytes(const VtiDocument& d, std::uint64_t expectedBytes) {
  std::vector<std::byte> out;
  if (d.format == "ascii") {
    parseAscii(d, out, expectedBytes);
    return out;
  }
  const std::vector<std::byte> bytes = encodedBytes(d, expectedBytes);
  const std::size_t unit = d.header64 ? 8 : 4;
  if (!d.compressed) {
    const std::uint64_t length = headerValue(bytes, 0, d);
    if (length != expectedBytes) fail("the array holds ", length, " bytes, but the extent needs ", expectedBytes);
    if (bytes.size() - unit < length) fail("the array is truncated: ", bytes.size() - unit, " of ", length, " bytes");
    out.assign(bytes.begin() + std::ptrdiff_t(unit), bytes.begin() + std::ptrdiff_t(unit + length));
    return out;
  }
  const std::uint64_t blocks = headerValue(bytes, 0, d);
  const std::uint64_t blockSize = headerValue(bytes, 1, d);
  std::uint64_t lastSize = headerValue(bytes, 2, d);
  if (blocks == 0) {
    if (expectedBytes != 0) fail("the array has no compressed blocks");
    return out;
  }
  if (lastSize == 0) lastSize = blockSize;
  if (blocks > bytes.size() / unit || blockSize == 0 || lastSize > blockSize ||
      (blocks - 1) > (expectedBytes / blockSize) || (blocks - 1) * blockSize + lastSize != expectedBytes) {
    fail("the compressed block header (", blocks, " blocks of ", blockSize, ", last ", lastSize,
         ") does not match the ", expectedBytes, " bytes the extent needs");
  }
  out.resize(expectedBytes);
  std::uint64_t in = (3 + blocks) * unit;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const std::uint64_t size = headerValue(bytes, 3 + b, d);
    if (in > bytes.size() || size > bytes.size() - in) fail("compressed block ", b, " is truncated");
    const std::uint64_t outSize = b + 1 == blocks ? lastSize : blockSize;
    inflateExactly(std::span(bytes.data() + in, size), std::span(out.data() + b * blockSize, outSize),
                   concat("compressed block ", b));
    in += size;
  }
  return out;
}

LoadedVolume readVti(const std::filesystem::path& file, const ReadOptions& options) {
  requireFile(file);
  const std::string where = concat("VTK XML file ", quoted(file), ": ");
  const std::uintmax_t size = fileSize(file);
  if (size == 0) fail(where, "the file is empty");
  if (size > availableMemoryBytes()) fail(where, "the file (", size, " bytes) does not fit in the available memory");
  std::string bytes(size, '\0');
  std::ifstream in(file, std::ios::binary);
  in.read(bytes.data(), std::streamsize(size));
  if (std::uintmax_t(in.gcount()) != size) fail(where, "read failed");
  try {
    const VtiDocument d = parseVti(bytes);
    SampleLayout layout{.type = d.type, .components = d.components, .swapBytes = d.bigEndian && sampleSize(d.type) > 1};
    layout.component = pickComponent(file, d.components, options);
    const std::uint64_t needed = checkVolumeSize(file, d.dims(), layout.voxelBytes(), size);
    Volume volume = allocateVolume(file, d.dims(), storageType(d.type), needed + size);
    const std::vector<std::byte> data = vtiArrayBytes(d, needed);
    convertSamples(data, layout, volume, 0);
    volume.spacing = d.spacing;
    volume.direction = d.direction;
    const glm::dvec3 first(double(d.extent[0]), double(d.extent[2]), double(d.extent[4]));
    // VTK points are voxel centres: point (x0, y0, z0) is voxel 0.
    volume.origin = d.origin + d.direction * (first * d.spacing) - d.direction * (0.5 * d.spacing);
    LoadedVolume loaded{std::move(volume), 0, {}};
    loaded.info.format = std::string("VTK XML image data (") + d.format + (d.compressed ? ", zlib" : "") + ")";
    loaded.info.fileType = std::string(sampleTypeName(d.type));
    loaded.info.components = d.components;
    loaded.info.component = layout.component;
    if (!d.arrayName.empty()) loaded.info.notes.push_back("array \"" + d.arrayName + "\"");
    return loaded;
  } catch (const Error& error) {
    const std::string message = error.what();
    if (message.find(quoted(file)) != std::string::npos) throw;
    fail(where, message);
  }
}

}  // namespace voltra::io
