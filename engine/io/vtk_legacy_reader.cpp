#include "io/vtk_legacy_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>

#include "core/error.hpp"
#include "io/byte_stream.hpp"
#include "io/text_fields.hpp"
#include "io/volume_limits.hpp"

namespace voltra::io {
namespace {

// Header lines are short; a longer one is binary data read as text (a broken header).
constexpr std::size_t kMaxLineLength = 4096;
// ASCII values are parsed into a chunk of this many voxels, then converted into the volume.
constexpr std::size_t kAsciiChunkVoxels = std::size_t(1) << 16;

std::string shown(const std::string& text) {
  return "\"" + (text.size() > 60 ? text.substr(0, 60) + "..." : text) + "\"";
}

// The file as lines and words, counting lines for the messages. Whitespace-only lines are
// skipped wherever VTK skips them (everywhere but the title line).
class Lines {
 public:
  Lines(std::istream& in, int lineNumber) : in_(in), number_(lineNumber) {}

  // The next line without its end ('\n' or "\r\n"); false at the end of the file.
  bool next(std::string& text) {
    text.clear();
    char c;
    bool any = false;
    while (in_.get(c)) {
      any = true;
      if (c == '\n') break;
      if (text.size() == kMaxLineLength)
        fail("line ", number_ + 1, ": longer than ", kMaxLineLength,
             " characters (binary data where a header line should be?)");
      text += c;
    }
    if (!any) return false;
    ++number_;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    return true;
  }

  // The words of the next line that holds any; none at the end of the file.
  std::vector<std::string> nextWords() {
    std::string text;
    while (next(text)) {
      std::vector<std::string> words;
      std::size_t i = 0;
      while (i < text.size()) {
        while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
        const std::size_t start = i;
        while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
        if (i > start) words.push_back(text.substr(start, i - start));
      }
      if (!words.empty()) return words;
    }
    return {};
  }

  // The next whitespace-separated token of ASCII data; false at the end of the file.
  bool nextToken(std::string& token) {
    token.clear();
    char c;
    while (in_.get(c)) {
      if (c == '\n') ++number_;
      if (!std::isspace(static_cast<unsigned char>(c))) {
        token += c;
        break;
      }
    }
    if (token.empty()) return false;
    tokenLine_ = number_ + 1;
    while (in_.get(c)) {
      if (std::isspace(static_cast<unsigned char>(c))) {
        if (c == '\n') ++number_;
        break;
      }
      if (token.size() == 64) fail("line ", tokenLine_, ": a value longer than 64 characters");
      token += c;
    }
    return true;
  }

  int number() const { return number_; }        // the last line read whole
  int tokenLine() const { return tokenLine_; }  // the line of the last token
  void setNumber(int number) { number_ = number; }
  std::istream& stream() { return in_; }

 private:
  std::istream& in_;
  int number_;  // lines read so far
  int tokenLine_ = 0;
};

template <typename T>
T parseNumber(const std::string& word, int line, const std::string& what) {
  T value{};
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (ec != std::errc() || end != word.data() + word.size())
    fail("line ", line, ": expected ", what, ", got ", shown(word));
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(value)) fail("line ", line, ": ", what, " must be finite, got ", shown(word));
  }
  return value;
}

void expectWords(const std::vector<std::string>& words, std::size_t count, int line, const std::string& form) {
  if (words.size() < count)
    fail("line ", line, ": expected \"", form, "\", got ", shown(words.empty() ? "" : words[0]));
}

std::optional<SampleType> dataType(const std::string& name, int line) {
  const std::string n = upper(name);
  if (n == "UNSIGNED_CHAR") return SampleType::kUint8;
  if (n == "CHAR" || n == "SIGNED_CHAR") return SampleType::kInt8;
  if (n == "UNSIGNED_SHORT") return SampleType::kUint16;
  if (n == "SHORT") return SampleType::kInt16;
  if (n == "UNSIGNED_INT") return SampleType::kUint32;
  if (n == "INT") return SampleType::kInt32;
  if (n == "FLOAT") return SampleType::kFloat32;
  if (n == "DOUBLE") return SampleType::kFloat64;
  if (n == "BIT" || n == "LONG" || n == "UNSIGNED_LONG" || n == "VTKIDTYPE" || n == "VTKTYPEINT64" ||
      n == "VTKTYPEUINT64") {
    return std::nullopt;  // read to be skipped; refused when chosen
  }
  fail("line ", line, ": unknown data type ", shown(name),
       " (expected unsigned_char, char, unsigned_short, short, unsigned_int, int, float or double)");
}

// Bytes of one value in a BINARY file, for skipping arrays voltra does not read.
std::uint64_t binaryValueBytes(const std::string& name) {
  const std::string n = upper(name);
  if (n == "UNSIGNED_CHAR" || n == "CHAR" || n == "SIGNED_CHAR") return 1;
  if (n == "UNSIGNED_SHORT" || n == "SHORT") return 2;
  if (n == "UNSIGNED_INT" || n == "INT" || n == "FLOAT") return 4;
  return 8;  // double and the 64-bit integers; "bit" arrays are not skippable, refused below
}

struct Array {
  std::string attribute, name, typeName;
  std::optional<SampleType> type;
  int components = 1;
  std::uint64_t offset = 0;
  int line = 0;      // of the attribute
  int dataLine = 0;  // the last line before its values
};

class HeaderParser {
 public:
  explicit HeaderParser(std::istream& in) : lines_(in, 0), in_(in) {
    in_.seekg(0, std::ios::end);
    size_ = std::uint64_t(in_.tellg());
    in_.seekg(0);
  }

  VtkLegacyHeader parse() {
    std::string text;
    if (!lines_.next(text) || upper(text).find("# VTK DATAFILE VERSION") != 0)
      fail("line 1: expected \"# vtk DataFile Version x.x\", got ", shown(text));
    if (!lines_.next(text)) fail("line 2: expected the title line, got the end of the file");
    auto words = lines_.nextWords();
    const std::string format = words.empty() ? "" : upper(words[0]);
    if (format != "ASCII" && format != "BINARY")
      fail("line ", lines_.number(), ": expected ASCII or BINARY, got ", shown(words.empty() ? "" : words[0]));
    header_.binary = format == "BINARY";
    words = lines_.nextWords();
    if (words.empty() || upper(words[0]) != "DATASET")
      fail("line ", lines_.number(), ": expected \"DATASET STRUCTURED_POINTS\", got ",
           shown(words.empty() ? "" : words[0]));
    expectWords(words, 2, lines_.number(), "DATASET STRUCTURED_POINTS");
    if (upper(words[1]) != "STRUCTURED_POINTS") {
      fail("line ", lines_.number(), ": DATASET ", words[1],
           " is not supported (voltra reads image data: DATASET STRUCTURED_POINTS)");
    }
    parseGeometry();
    return parseAttributes();
  }

 private:
  void parseGeometry() {
    bool dims = false;
    while (true) {
      const auto words = lines_.nextWords();
      const int line = lines_.number();
      if (words.empty()) fail("line ", line, ": the file ends before POINT_DATA");
      const std::string key = upper(words[0]);
      if (key == "DIMENSIONS") {
        expectWords(words, 4, line, "DIMENSIONS nx ny nz");
        for (int i = 0; i < 3; ++i) {
          header_.dims[i] = parseNumber<std::int64_t>(words[1 + i], line, "a whole number of points");
          if (header_.dims[i] < 1) fail("line ", line, ": DIMENSIONS ", words[1 + i], " on axis ", i, " (at least 1)");
        }
        dims = true;
      } else if (key == "SPACING" || key == "ASPECT_RATIO") {
        expectWords(words, 4, line, key + " sx sy sz");
        for (int i = 0; i < 3; ++i) header_.spacing[i] = parseNumber<double>(words[1 + i], line, "a spacing");
      } else if (key == "ORIGIN") {
        expectWords(words, 4, line, "ORIGIN x y z");
        for (int i = 0; i < 3; ++i) header_.origin[i] = parseNumber<double>(words[1 + i], line, "a coordinate");
      } else if (key == "DIRECTION") {
        expectWords(words, 10, line, "DIRECTION and 9 numbers");
        for (int r = 0; r < 3; ++r) {
          for (int c = 0; c < 3; ++c)
            header_.direction[c][r] = parseNumber<double>(words[1 + 3 * r + c], line, "a direction cosine");
        }
      } else if (key == "FIELD") {
        skipField(words, line);
      } else if (key == "METADATA") {
        skipMetadata();
      } else if (key == "POINT_DATA" || key == "CELL_DATA") {
        if (!dims) fail("line ", line, ": ", words[0], " before DIMENSIONS");
        startSection(words, line);
        return;
      } else {
        fail("line ", line, ": expected DIMENSIONS, SPACING, ORIGIN, DIRECTION or POINT_DATA, got ", shown(words[0]));
      }
    }
  }

  // 0 when the product overflows (no count matches it then).
  std::uint64_t points() const {
    std::uint64_t xy = 0, xyz = 0;
    if (__builtin_mul_overflow(std::uint64_t(header_.dims[0]), std::uint64_t(header_.dims[1]), &xy) ||
        __builtin_mul_overflow(xy, std::uint64_t(header_.dims[2]), &xyz)) {
      return 0;
    }
    return xyz;
  }

  void startSection(const std::vector<std::string>& words, int line) {
    expectWords(words, 2, line, words[0] + " n");
    const auto count = parseNumber<std::uint64_t>(words[1], line, "a count");
    pointSection_ = upper(words[0]) == "POINT_DATA";
    if (pointSection_ && (points() == 0 || count != points())) {
      fail("line ", line, ": POINT_DATA ", count, " does not match DIMENSIONS ", header_.dims[0], " ", header_.dims[1],
           " ", header_.dims[2], " (", points(), " points)");
    }
    count_ = count;
  }

  VtkLegacyHeader parseAttributes() {
    std::optional<Array> fallback;
    while (true) {
      const auto words = lines_.nextWords();
      const int line = lines_.number();
      if (words.empty()) break;
      const std::string key = upper(words[0]);
      if (key == "POINT_DATA" || key == "CELL_DATA") {
        startSection(words, line);
        continue;
      }
      if (key == "FIELD") {
        skipField(words, line);
        continue;
      }
      if (key == "METADATA") {
        skipMetadata();
        continue;
      }
      Array array;
      array.attribute = key;
      array.line = line;
      std::uint64_t tuples = count_;
      if (key == "SCALARS") {
        expectWords(words, 3, line, "SCALARS name type [components]");
        array.components = words.size() > 3 ? parseNumber<int>(words[3], line, "a number of components") : 1;
        setType(array, words[2], line);
        lookupTableLine(array);
      } else if (key == "COLOR_SCALARS") {
        expectWords(words, 3, line, "COLOR_SCALARS name components");
        array.components = parseNumber<int>(words[2], line, "a number of components");
        setType(array, header_.binary ? "unsigned_char" : "float", line);
      } else if (key == "VECTORS" || key == "NORMALS" || key == "TENSORS" || key == "TENSORS6") {
        expectWords(words, 3, line, key + " name type");
        array.components = key == "TENSORS" ? 9 : key == "TENSORS6" ? 6 : 3;
        setType(array, words[2], line);
      } else if (key == "TEXTURE_COORDINATES") {
        expectWords(words, 4, line, "TEXTURE_COORDINATES name dimension type");
        array.components = parseNumber<int>(words[2], line, "a dimension");
        setType(array, words[3], line);
      } else if (key == "GLOBAL_IDS" || key == "PEDIGREE_IDS") {
        expectWords(words, 3, line, key + " name type");
        setType(array, words[2], line);
      } else if (key == "LOOKUP_TABLE") {
        expectWords(words, 3, line, "LOOKUP_TABLE name size");
        array.components = 4;
        tuples = parseNumber<std::uint64_t>(words[2], line, "a table size");
        setType(array, header_.binary ? "unsigned_char" : "float", line);
      } else {
        fail("line ", line, ": expected a data attribute (SCALARS, COLOR_SCALARS, VECTORS, ...), got ",
             shown(words[0]));
      }
      if (array.components < 1 || array.components > 64)
        fail("line ", line, ": ", array.components, " components (1 to 64 are read)");
      array.name = words[1];
      array.offset = position();
      array.dataLine = lines_.number();
      const bool candidate = pointSection_ && key != "LOOKUP_TABLE";
      if (candidate && key == "SCALARS") return chosen(array);
      if (candidate && !fallback) fallback = array;
      std::uint64_t values = 0;
      if (__builtin_mul_overflow(tuples, std::uint64_t(array.components), &values)) values = ~std::uint64_t(0);
      skipValues(values, array.typeName, line);
    }
    if (!fallback) fail("line ", lines_.number(), ": the file ends without point data (POINT_DATA and SCALARS)");
    in_.clear();
    in_.seekg(std::streamoff(fallback->offset));
    return chosen(*fallback);
  }

  void setType(Array& array, const std::string& name, int line) {
    array.typeName = name;
    array.type = dataType(name, line);
    if (!array.type && header_.binary && upper(name) == "BIT") fail("line ", line, ": bit arrays are not supported");
  }

  // SCALARS is followed by "LOOKUP_TABLE name". ASCII values may follow without it (a
  // number is no keyword); in a BINARY file the values could look like anything.
  void lookupTableLine(const Array& array) {
    const std::uint64_t before = position();
    const int line = lines_.number();
    const auto words = lines_.nextWords();
    if (!words.empty() && upper(words[0]) == "LOOKUP_TABLE") return;
    if (header_.binary) {
      fail("line ", lines_.number(), ": expected \"LOOKUP_TABLE name\" after SCALARS ", array.typeName, " (line ", line,
           "), got ", shown(words.empty() ? "the end of the file" : words[0]));
    }
    in_.clear();
    in_.seekg(std::streamoff(before));
    lines_.setNumber(line);
  }

  VtkLegacyHeader chosen(const Array& array) {
    if (!array.type) {
      fail("line ", array.line, ": ", array.attribute, " ", array.name, " of type ", array.typeName,
           " is not supported (64-bit integers and bits are not; unsigned_char to double are)");
    }
    header_.attribute = array.attribute;
    header_.arrayName = array.name;
    header_.type = *array.type;
    header_.components = array.components;
    header_.dataOffset = array.offset;
    header_.dataLine = array.dataLine;
    return header_;
  }

  std::uint64_t position() {
    const auto at = in_.tellg();
    if (at < 0) fail("line ", lines_.number(), ": cannot tell the position in the file");
    return std::uint64_t(at);
  }

  void skipValues(std::uint64_t count, const std::string& typeName, int line) {
    if (count > size_) fail("line ", line, ": the array's ", count, " values cannot fit in the file");
    if (header_.binary) {
      if (upper(typeName) == "BIT") fail("line ", line, ": bit arrays are not supported");
      const std::uint64_t bytes = count * binaryValueBytes(typeName);
      const std::uint64_t at = position();
      if (bytes > size_ - std::min(at, size_))
        fail("line ", line, ": the array needs ", bytes, " bytes, but the file ends after ",
             size_ - std::min(at, size_));
      in_.seekg(std::streamoff(at + bytes));
      return;
    }
    std::string token;
    for (std::uint64_t i = 0; i < count; ++i) {
      if (!lines_.nextToken(token))
        fail("line ", lines_.number(), ": the file ends after ", i, " of the ", count, " values of the array of line ",
             line);
    }
  }

  void skipField(const std::vector<std::string>& words, int line) {
    expectWords(words, 3, line, "FIELD name arrays");
    const int arrays = parseNumber<int>(words[2], line, "a number of arrays");
    if (arrays < 0) fail("line ", line, ": a negative number of arrays");
    for (int a = 0; a < arrays; ++a) {
      const auto array = lines_.nextWords();
      const int at = lines_.number();
      if (!array.empty() && upper(array[0]) == "NULL_ARRAY") continue;
      expectWords(array, 4, at, "name components tuples type");
      const auto components = parseNumber<std::uint64_t>(array[1], at, "a number of components");
      const auto tuples = parseNumber<std::uint64_t>(array[2], at, "a number of tuples");
      dataType(array[3], at);
      if (components > (1u << 20) || tuples > size_) fail("line ", at, ": a field array larger than the file");
      skipValues(components * tuples, array[3], at);
    }
  }

  // VTK 5.1's METADATA block ends at a blank line.
  void skipMetadata() {
    std::string text;
    while (lines_.next(text)) {
      if (text.find_first_not_of(" \t") == std::string::npos) return;
    }
  }

  Lines lines_;
  std::istream& in_;
  std::uint64_t size_ = 0;
  VtkLegacyHeader header_;
  bool pointSection_ = false;
  std::uint64_t count_ = 0;
};

}  // namespace

VtkLegacyHeader parseVtkLegacyHeader(std::istream& in) { return HeaderParser(in).parse(); }

void readVtkLegacyAscii(std::istream& in, const VtkLegacyHeader& header, const SampleLayout& layout, Volume& volume) {
  Lines lines(in, header.dataLine);
  const std::size_t sample = sampleSize(layout.type);
  const std::size_t perVoxel = std::size_t(layout.components);
  const std::size_t voxelsPerChunk = kAsciiChunkVoxels;
  std::vector<std::byte> chunk(voxelsPerChunk * perVoxel * sample);
  const bool isFloat = layout.type == SampleType::kFloat32 || layout.type == SampleType::kFloat64;
  std::string token;
  const std::size_t total = volume.voxelCount();
  for (std::size_t first = 0; first < total; first += voxelsPerChunk) {
    const std::size_t count = std::min(voxelsPerChunk, total - first);
    for (std::size_t i = 0; i < count * perVoxel; ++i) {
      const std::uint64_t index = first * perVoxel + i;
      if (!lines.nextToken(token)) {
        fail("line ", lines.number(), ": the file ends after ", index, " of the ", total * perVoxel, " values of ",
             header.attribute, " ", header.arrayName);
      }
      double value = 0.0;
      const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
      if (ec != std::errc() || end != token.data() + token.size())
        fail("line ", lines.tokenLine(), ": value ", index, " is ", shown(token), ", not a number");
      if (!isFloat && !std::isfinite(value))
        fail("line ", lines.tokenLine(), ": value ", index, " is not finite in an integer array");
      storeSample(value, layout.type, chunk.data() + i * sample);
    }
    convertSamples(std::span(chunk.data(), count * perVoxel * sample), layout, volume, first);
  }
}

LoadedVolume readVtkLegacy(const std::filesystem::path& file, const ReadOptions& options) {
  requireFile(file);
  const std::string where = concat("VTK file ", quoted(file), ": ");
  std::ifstream in(file, std::ios::binary);
  VtkLegacyHeader header;
  try {
    header = parseVtkLegacyHeader(in);
  } catch (const Error& error) {
    fail(where, error.what());
  }
  SampleLayout layout{.type = header.type, .components = header.components};
  layout.swapBytes = header.binary && sampleSize(header.type) > 1;  // BINARY is big-endian
  layout.component = pickComponent(file, header.components, options);
  const std::uint64_t needed = checkVolumeSize(file, header.dims, layout.voxelBytes());
  const VoxelType target = storageType(header.type);
  if (header.binary) {
    const std::uint64_t size = fileSize(file);
    if (size < header.dataOffset || size - header.dataOffset < needed) {
      fail("VTK file ", quoted(file), " has ", size - std::min(size, header.dataOffset),
           " bytes of voxels after its header, but its DIMENSIONS need ", needed,
           " (the file is truncated or its header is wrong)");
    }
  }
  Volume volume = allocateVolume(
      file, header.dims, target,
      header.binary ? readVoxelsScratchBytes(layout, target, needed) : kAsciiChunkVoxels * layout.voxelBytes());
  if (header.binary) {
    FileStream stream(file, header.dataOffset);
    readVoxels(stream, layout, volume,
               concat("DIMENSIONS ", header.dims[0], " ", header.dims[1], " ", header.dims[2], " of ",
                      sampleTypeName(header.type)));
  } else {
    try {
      readVtkLegacyAscii(in, header, layout, volume);
    } catch (const Error& error) {
      fail(where, error.what());
    }
  }
  volume.spacing = header.spacing;
  volume.direction = header.direction;
  volume.origin = header.origin - header.direction * (0.5 * header.spacing);  // VTK points are voxel centres
  LoadedVolume loaded{std::move(volume), 0, {}};
  loaded.info.format = header.binary ? "VTK legacy (binary)" : "VTK legacy (ASCII)";
  loaded.info.fileType = std::string(sampleTypeName(header.type));
  loaded.info.components = header.components;
  loaded.info.component = layout.component;
  loaded.info.notes.push_back(concat(header.attribute, " \"", header.arrayName, "\""));
  return loaded;
}

}  // namespace voltra::io
