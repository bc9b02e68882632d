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

std::array<std::int64_t, 6> parseExtent(const char* text, const char* what) {
  const auto values = numbers(text, 6, what);
  std::array<std::int64_t, 6> extent{};
  for (int i = 0; i < 6; ++i) {
    if (std::abs(values[i]) > 2147483647.0 || values[i] != std::floor(values[i])) fail(what, ": not integers");
    extent[i] = std::int64_t(values[i]);
  }
  return extent;
}

// Origin, Spacing and Direction (row-major; columns are the axes) of an ImageData or
// PImageData element, where given.
void readImageGeometry(const XMLElement* image, glm::dvec3& origin, glm::dvec3& spacing, glm::dmat3& direction) {
  if (const char* text = image->Attribute("Origin")) {
    const auto o = numbers(text, 3, "Origin");
    origin = {o[0], o[1], o[2]};
  }
  if (const char* text = image->Attribute("Spacing")) {
    const auto v = numbers(text, 3, "Spacing");
    spacing = {v[0], v[1], v[2]};
  }
  if (const char* text = image->Attribute("Direction")) {
    const auto m = numbers(text, 9, "Direction");
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) direction[c][r] = m[3 * r + c];
    }
  }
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
std::vector<std::byte> encodedBytes(const VtiDocument& d, const VtiPiece& p, std::uint64_t expectedBytes) {
  if (p.format == "binary") return decodeBase64(p.text);
  // Appended raw: only the array's own bytes (header + data) are copied.
  if (p.appendedOffset > d.appended.size())
    fail("the appended data offset ", p.appendedOffset, " is past the end of the file");
  const std::string_view rest = d.appended.substr(std::size_t(p.appendedOffset));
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

void parseAscii(const VtiDocument& d, const VtiPiece& piece, std::vector<std::byte>& out, std::uint64_t expectedBytes) {
  const std::size_t size = sampleSize(d.type);
  const std::uint64_t count = expectedBytes / size;
  out.resize(expectedBytes);
  const char* p = piece.text.data();
  const char* end = p + piece.text.size();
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
    storeSample(value, d.type, out.data() + i * size);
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
  d.extent = parseExtent(image->Attribute("WholeExtent"), "WholeExtent");
  readImageGeometry(image, d.origin, d.spacing, d.direction);
  const XMLElement* first = image->FirstChildElement("Piece");
  if (!first) fail("no Piece element");
  for (const XMLElement* piece = first; piece; piece = piece->NextSiblingElement("Piece")) {
    VtiPiece p;
    p.extent = d.extent;
    if (const char* pieceExtent = piece->Attribute("Extent")) {
      p.extent = parseExtent(pieceExtent, "Piece Extent");
    } else if (first->NextSiblingElement("Piece")) {
      fail("piece ", d.pieces.size(), " of several has no Extent");
    }
    for (int axis = 0; axis < 3; ++axis) {
      if (p.extent[2 * axis] > p.extent[2 * axis + 1] || p.extent[2 * axis] < d.extent[2 * axis] ||
          p.extent[2 * axis + 1] > d.extent[2 * axis + 1]) {
        fail("piece ", d.pieces.size(), "'s Extent is not inside the WholeExtent");
      }
    }
    const XMLElement* pointData = piece->FirstChildElement("PointData");
    if (!pointData || !pointData->FirstChildElement("DataArray")) {
      fail(piece->FirstChildElement("CellData") ? "cell data is not supported (voltra reads point data)"
                                                : "no PointData array");
    }
    // The array named by Scalars, else the one the first piece read, else the first.
    const char* wanted = pointData->Attribute("Scalars");
    if (!wanted && !d.pieces.empty()) wanted = d.arrayName.c_str();
    const XMLElement* array = pointData->FirstChildElement("DataArray");
    for (const XMLElement* a = array; wanted && a; a = a->NextSiblingElement("DataArray")) {
      if (a->Attribute("Name", wanted)) {
        array = a;
        break;
      }
    }
    const char* arrayType = array->Attribute("type");
    const auto sample = vtkType(arrayType ? arrayType : "");
    if (!sample) fail("array type \"", arrayType ? arrayType : "", "\" is not supported");
    const int components = array->IntAttribute("NumberOfComponents", 1);
    if (components < 1 || components > 64) fail("NumberOfComponents ", components, " is out of range");
    const std::string name = array->Attribute("Name") ? array->Attribute("Name") : "";
    if (d.pieces.empty()) {
      d.arrayName = name;
      d.type = *sample;
      d.components = components;
    } else if (*sample != d.type || components != d.components || name != d.arrayName) {
      fail("piece ", d.pieces.size(), "'s array (\"", name, "\") is not of the first piece's type and components");
    }
    p.format = array->Attribute("format") ? array->Attribute("format") : "";
    if (p.format == "appended") {
      const int64_t offset = array->Int64Attribute("offset", -1);
      if (offset < 0) fail("an appended array without a valid offset");
      if (appendedTag == std::string_view::npos) fail("an appended array, but no AppendedData element");
      p.appendedOffset = std::uint64_t(offset);
    } else if (p.format == "binary" || p.format == "ascii") {
      p.text = array->GetText() ? array->GetText() : "";
    } else {
      fail("array format \"", p.format, "\" is not binary, ascii or appended");
    }
    d.pieces.push_back(std::move(p));
  }
  return d;
}

std::vector<std::byte> vtiArrayBytes(const VtiDocument& d, std::uint64_t expectedBytes) {
  if (d.pieces.size() != 1) fail("internal: ", d.pieces.size(), " pieces, not one");
  return vtiArrayBytes(d, d.pieces.front(), expectedBytes);
}

std::vector<std::byte> vtiArrayBytes(const VtiDocument& d, const VtiPiece& piece, std::uint64_t expectedBytes) {
  std::vector<std::byte> out;
  if (piece.format == "ascii") {
    parseAscii(d, piece, out, expectedBytes);
    return out;
  }
  const std::vector<std::byte> bytes = encodedBytes(d, piece, expectedBytes);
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

namespace {

std::string readWhole(const std::filesystem::path& file, const std::string& where) {
  const std::uintmax_t size = fileSize(file);
  if (size == 0) fail(where, "the file is empty");
  if (size > availableMemoryBytes()) fail(where, "the file (", size, " bytes) does not fit in the available memory");
  std::string bytes(size, '\0');
  std::ifstream in(file, std::ios::binary);
  in.read(bytes.data(), std::streamsize(size));
  if (std::uintmax_t(in.gcount()) != size) fail(where, "read failed");
  return bytes;
}

// Decodes each piece of `d` and converts it into `volume`, whose voxel 0 is the first point
// of `whole`; `covered` (one flag per voxel, or empty: one piece covers all) marks what was
// written. Pieces of point data share their boundary points, so they may overlap.
void placePieces(const VtiDocument& d, const SampleLayout& layout, const std::array<std::int64_t, 6>& whole,
                 Volume& volume, std::vector<bool>& covered) {
  const std::size_t voxelBytes = layout.voxelBytes();
  for (std::size_t i = 0; i < d.pieces.size(); ++i) {
    const VtiPiece& piece = d.pieces[i];
    for (int axis = 0; axis < 3; ++axis) {
      if (piece.extent[2 * axis] < whole[2 * axis] || piece.extent[2 * axis + 1] > whole[2 * axis + 1])
        fail("piece ", i, "'s Extent is outside the whole extent");
    }
    const auto dims = piece.dims();
    const std::uint64_t bytes = std::uint64_t(dims[0]) * std::uint64_t(dims[1]) * std::uint64_t(dims[2]) * voxelBytes;
    const std::vector<std::byte> data = vtiArrayBytes(d, piece, bytes);
    const std::size_t row = std::size_t(dims[0]) * voxelBytes;
    for (std::int64_t z = 0; z < dims[2]; ++z) {
      for (std::int64_t y = 0; y < dims[1]; ++y) {
        const std::size_t first = volume.index(int(piece.extent[0] - whole[0]), int(y + piece.extent[2] - whole[2]),
                                               int(z + piece.extent[4] - whole[4]));
        convertSamples(std::span(data.data() + std::size_t(z * dims[1] + y) * row, row), layout, volume, first);
        if (!covered.empty()) std::fill_n(covered.begin() + std::ptrdiff_t(first), dims[0], true);
      }
    }
  }
}

void setVtkGeometry(Volume& volume, const std::array<std::int64_t, 6>& extent, glm::dvec3 origin, glm::dvec3 spacing,
                    const glm::dmat3& direction) {
  volume.spacing = spacing;
  volume.direction = direction;
  const glm::dvec3 first{double(extent[0]), double(extent[2]), double(extent[4])};
  // VTK points are voxel centres: point (x0, y0, z0) is voxel 0.
  volume.origin = origin + direction * (first * spacing) - direction * (0.5 * spacing);
}

std::array<std::int64_t, 3> extentDims(const std::array<std::int64_t, 6>& e) {
  return {e[1] - e[0] + 1, e[3] - e[2] + 1, e[5] - e[4] + 1};
}

}  // namespace

PvtiDocument parsePvti(std::string_view text) {
  tinyxml2::XMLDocument document;
  if (document.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    fail("not valid XML: ", document.ErrorStr() ? document.ErrorStr() : "parse error");
  const XMLElement* root = document.FirstChildElement("VTKFile");
  if (!root) fail("no VTKFile element");
  const char* type = root->Attribute("type");
  if (!type || std::string_view(type) != "PImageData")
    fail("VTKFile type is \"", type ? type : "", "\", not \"PImageData\"");
  const XMLElement* image = root->FirstChildElement("PImageData");
  if (!image) fail("no PImageData element");
  PvtiDocument d;
  d.extent = parseExtent(image->Attribute("WholeExtent"), "WholeExtent");
  for (int axis = 0; axis < 3; ++axis) {
    if (d.extent[2 * axis] > d.extent[2 * axis + 1]) fail("WholeExtent: an empty range on axis ", axis);
  }
  readImageGeometry(image, d.origin, d.spacing, d.direction);
  for (const XMLElement* piece = image->FirstChildElement("Piece"); piece; piece = piece->NextSiblingElement("Piece")) {
    const char* source = piece->Attribute("Source");
    if (!source || !*source) fail("piece ", d.sources.size(), " has no Source file");
    d.sources.emplace_back(source);
  }
  if (d.sources.empty()) fail("no Piece element");
  return d;
}

LoadedVolume readVti(const std::filesystem::path& file, const ReadOptions& options) {
  requireFile(file);
  const std::string where = concat("VTK XML file ", quoted(file), ": ");
  const std::string bytes = readWhole(file, where);
  try {
    const VtiDocument d = parseVti(bytes);
    SampleLayout layout{.type = d.type, .components = d.components, .swapBytes = d.bigEndian && sampleSize(d.type) > 1};
    layout.component = pickComponent(file, d.components, options);
    const std::uint64_t needed = checkVolumeSize(file, d.dims(), layout.voxelBytes(), bytes.size());
    Volume volume = allocateVolume(file, d.dims(), storageType(d.type), needed + bytes.size());
    const bool whole = d.pieces.size() == 1 && d.pieces.front().extent == d.extent;
    std::vector<bool> covered(whole ? 0 : volume.voxelCount(), false);
    placePieces(d, layout, d.extent, volume, covered);
    if (std::find(covered.begin(), covered.end(), false) != covered.end())
      fail("the pieces do not cover the WholeExtent (", std::count(covered.begin(), covered.end(), false),
           " points missing)");
    setVtkGeometry(volume, d.extent, d.origin, d.spacing, d.direction);
    LoadedVolume loaded{std::move(volume), 0, {}};
    loaded.info.format = std::string("VTK XML image data (") + d.pieces.front().format +
                         (d.compressed ? ", zlib" : "") +
                         (d.pieces.size() > 1 ? concat(", ", d.pieces.size(), " pieces") : "") + ")";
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

LoadedVolume readPvti(const std::filesystem::path& file, const ReadOptions& options) {
  requireFile(file);
  const std::string where = concat("VTK XML parallel file ", quoted(file), ": ");
  PvtiDocument p;
  try {
    p = parsePvti(readWhole(file, where));
  } catch (const Error& error) {
    fail(where, error.what());
  }
  std::optional<Volume> volume;
  SampleLayout layout;
  std::vector<bool> covered;
  for (const std::string& source : p.sources) {
    const std::filesystem::path piece = file.parent_path() / source;
    requireFile(piece, concat("piece file (Source of ", quoted(file), ")"));
    const std::string pieceWhere = concat("VTK XML piece ", quoted(piece), ": ");
    const std::string bytes = readWhole(piece, pieceWhere);
    try {
      const VtiDocument d = parseVti(bytes);
      if (!volume) {
        layout = {.type = d.type, .components = d.components, .swapBytes = d.bigEndian && sampleSize(d.type) > 1};
        layout.component = pickComponent(file, d.components, options);
        volume = allocateVolume(file, extentDims(p.extent), storageType(d.type), 2 * bytes.size());
        covered.assign(volume->voxelCount(), false);
      } else if (d.type != layout.type || d.components != layout.components) {
        fail("its array is not of the first piece's type and components");
      }
      if (glm::length(d.spacing - p.spacing) > 1e-9 * glm::length(p.spacing) ||
          glm::length(d.origin - p.origin) > 1e-9 * (1.0 + glm::length(p.origin))) {
        fail("its Origin or Spacing differs from the parallel file's");
      }
      layout.swapBytes = d.bigEndian && sampleSize(d.type) > 1;
      placePieces(d, layout, p.extent, *volume, covered);
    } catch (const Error& error) {
      const std::string message = error.what();
      if (message.find(quoted(piece)) != std::string::npos) throw;
      fail(pieceWhere, message);
    }
  }
  const auto missing = std::count(covered.begin(), covered.end(), false);
  if (missing > 0) fail(where, "its pieces do not cover the WholeExtent (", missing, " points missing)");
  setVtkGeometry(*volume, p.extent, p.origin, p.spacing, p.direction);
  LoadedVolume loaded{std::move(*volume), 0, {}};
  loaded.info.format = concat("VTK XML parallel image data (", p.sources.size(), " pieces)");
  loaded.info.fileType = std::string(sampleTypeName(layout.type));
  loaded.info.components = layout.components;
  loaded.info.component = layout.component;
  loaded.info.files = p.sources.size() + 1;
  return loaded;
}

}  // namespace voltra::io
