// Legacy VTK POLYDATA polylines: the POINTS, and each cell of LINES as one polyline, in the
// classic cell layout (count, indices ...) or version 5.1's OFFSETS and CONNECTIVITY arrays;
// ASCII or big-endian BINARY. VERTICES, POLYGONS and TRIANGLE_STRIPS are skipped, and the
// point and cell attributes after POINT_DATA or CELL_DATA are not read.
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>

#include "core/error.hpp"
#include "io/polyline_reader.hpp"
#include "io/text_fields.hpp"

namespace voltra::io {
namespace {

bool isSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

// Bytes per value of a VTK data type name; 0 for names it does not know.
int typeSize(const std::string& type) {
  if (type == "CHAR" || type == "UNSIGNED_CHAR") return 1;
  if (type == "SHORT" || type == "UNSIGNED_SHORT") return 2;
  if (type == "INT" || type == "UNSIGNED_INT" || type == "FLOAT" || type == "VTKTYPEINT32" || type == "VTKTYPEUINT32")
    return 4;
  if (type == "LONG" || type == "UNSIGNED_LONG" || type == "DOUBLE" || type == "VTKTYPEINT64" ||
      type == "VTKTYPEUINT64")
    return 8;
  return 0;
}

template <typename T>
T bigEndian(const char* bytes) {
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  if constexpr (std::endian::native == std::endian::little && sizeof(T) > 1) {
    using U = std::conditional_t<sizeof(T) == 2, uint16_t, std::conditional_t<sizeof(T) == 4, uint32_t, uint64_t>>;
    U bits;
    std::memcpy(&bits, &value, sizeof(T));
    bits = __builtin_bswap64(uint64_t(bits)) >> (64 - 8 * sizeof(T));
    std::memcpy(&value, &bits, sizeof(T));
  }
  return value;
}

double decode(const std::string& type, const char* bytes) {
  if (type == "CHAR") return bigEndian<int8_t>(bytes);
  if (type == "UNSIGNED_CHAR") return bigEndian<uint8_t>(bytes);
  if (type == "SHORT") return bigEndian<int16_t>(bytes);
  if (type == "UNSIGNED_SHORT") return bigEndian<uint16_t>(bytes);
  if (type == "INT" || type == "VTKTYPEINT32") return bigEndian<int32_t>(bytes);
  if (type == "UNSIGNED_INT" || type == "VTKTYPEUINT32") return bigEndian<uint32_t>(bytes);
  if (type == "FLOAT") return bigEndian<float>(bytes);
  if (type == "DOUBLE") return bigEndian<double>(bytes);
  if (type == "LONG" || type == "VTKTYPEINT64") return double(bigEndian<int64_t>(bytes));
  return double(bigEndian<uint64_t>(bytes));
}

class VtkText {
 public:
  VtkText(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  template <typename... Args>
  [[noreturn]] void error(const Args&... args) const {
    fail(name_, ": line ", reported_, ": ", args...);
  }

  // The next line, as it is (the header's lines are read so: a title may be blank).
  std::string_view rawLine() {
    if (pos_ >= text_.size()) error("the file ends early");
    const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
    const std::string_view line = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    reported_ = line_++;
    return line;
  }
  // The next line holding more than whitespace, trimmed; empty at the end of the text.
  std::string_view nextLine() {
    while (pos_ < text_.size()) {
      const std::string_view line = trim(rawLine());
      if (!line.empty()) return line;
    }
    return {};
  }
  bool startsWith(std::string_view keyword) {
    if (!binary_) skipSpace();
    return text_.substr(pos_, keyword.size()) == keyword;
  }

  void setBinary(bool binary) { binary_ = binary; }

  // `count` values of VTK `type` (upper case) as doubles, what naming them for errors.
  std::vector<double> values(std::size_t count, const std::string& type, const char* what) {
    const int size = typeSize(type);
    if (size == 0) error("unknown data type '", type, "' of ", what);
    const std::size_t left = text_.size() - std::min(pos_, text_.size());
    if (binary_ && count > left / std::size_t(size)) error(what, ": the file ends early");
    // An ASCII value takes at least 2 characters (a digit and a separator).
    if (!binary_ && count > left / 2 + 1) error(what, ": ", count, " values do not fit the file");
    std::vector<double> out(count);
    if (binary_) {
      for (std::size_t i = 0; i < count; ++i) out[i] = decode(type, text_.data() + pos_ + i * size);
      for (std::size_t i = 0; i < count * size; ++i) line_ += text_[pos_ + i] == '\n';
      pos_ += count * size;
      return out;
    }
    for (std::size_t i = 0; i < count; ++i) {
      skipSpace();
      reported_ = line_;
      std::size_t end = pos_;
      while (end < text_.size() && !isSpace(text_[end])) ++end;
      const std::string_view token = text_.substr(pos_, end - pos_);
      if (token.empty()) error(what, ": the file ends after ", i, " of ", count, " values");
      const auto [stop, failure] = std::from_chars(token.data(), token.data() + token.size(), out[i]);
      if (failure != std::errc() || stop != token.data() + token.size()) {
        error(what, ": '", token, "' is not a number");
      }
      pos_ = end;
    }
    return out;
  }

 private:
  void skipSpace() {
    while (pos_ < text_.size() && isSpace(text_[pos_])) line_ += text_[pos_++] == '\n';
  }

  std::string_view text_;
  const std::string& name_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;      // the line holding pos_
  std::size_t reported_ = 1;  // the line of what was read last, for errors
  bool binary_ = false;
};

std::vector<std::string> words(std::string_view line) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isSpace(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !isSpace(line[i])) ++i;
    if (i > start) out.emplace_back(line.substr(start, i - start));
  }
  return out;
}

std::size_t count(VtkText& text, const std::string& word, const char* what) {
  std::size_t value = 0;
  const auto [end, failure] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (failure != std::errc() || end != word.data() + word.size()) text.error(what, " '", word, "' is not a count");
  return value;
}

// Cells as index lists, from the classic layout or 5.1's offsets and connectivity.
std::vector<std::vector<double>> readCells(VtkText& text, const std::vector<std::string>& header) {
  if (header.size() != 3) text.error(header[0], ": expected '", header[0], " cells size'");
  const std::size_t first = count(text, header[1], "the cell count"), size = count(text, header[2], "the size");
  std::vector<std::vector<double>> cells;
  if (text.startsWith("OFFSETS")) {
    const std::vector<std::string> offsetsLine = words(text.nextLine());
    if (offsetsLine.size() != 2) text.error("expected 'OFFSETS type'");
    const std::vector<double> offsets = text.values(first, upper(offsetsLine[1]), "OFFSETS");
    const std::vector<std::string> connectivityLine = words(text.nextLine());
    if (connectivityLine.size() != 2 || upper(connectivityLine[0]) != "CONNECTIVITY") {
      text.error("expected 'CONNECTIVITY type' after the offsets");
    }
    const std::vector<double> connectivity = text.values(size, upper(connectivityLine[1]), "CONNECTIVITY");
    for (std::size_t c = 0; c + 1 < offsets.size(); ++c) {
      if (!(offsets[c] >= 0.0 && offsets[c] <= offsets[c + 1] && offsets[c + 1] <= double(size))) {
        text.error("OFFSETS: offset ", c + 1, " (", offsets[c + 1], ") does not follow ", offsets[c], " within ", size,
                   " indices");
      }
      cells.emplace_back(connectivity.begin() + std::ptrdiff_t(offsets[c]),
                         connectivity.begin() + std::ptrdiff_t(offsets[c + 1]));
    }
    return cells;
  }
  const std::vector<double> layout = text.values(size, "INT", header[0].c_str());
  std::size_t at = 0;
  for (std::size_t c = 0; c < first; ++c) {
    if (at >= layout.size()) text.error(header[0], ": cell ", c, " lies beyond the ", size, " values given");
    const double n = layout[at++];
    if (!(n >= 0.0 && n <= double(layout.size() - at))) {
      text.error(header[0], ": cell ", c, " claims ", n, " points, more than the values left");
    }
    cells.emplace_back(layout.begin() + std::ptrdiff_t(at), layout.begin() + std::ptrdiff_t(at + std::size_t(n)));
    at += std::size_t(n);
  }
  return cells;
}

}  // namespace

std::vector<Polyline> parsePolylinesVtk(std::string_view data, const std::string& name) {
  VtkText text(data, name);
  if (!trim(text.rawLine()).starts_with("# vtk DataFile Version")) {
    text.error("expected '# vtk DataFile Version x.y' (a legacy VTK file)");
  }
  text.rawLine();  // the title, possibly blank
  const std::string format = upper(text.nextLine());
  if (format != "ASCII" && format != "BINARY") text.error("expected ASCII or BINARY, got '", format, "'");
  const std::vector<std::string> dataset = words(upper(text.nextLine()));
  if (dataset.size() != 2 || dataset[0] != "DATASET") text.error("expected 'DATASET POLYDATA'");
  if (dataset[1] != "POLYDATA") text.error("the dataset is ", dataset[1], ", not POLYDATA: it holds no polylines");
  text.setBinary(format == "BINARY");

  std::vector<glm::dvec3> points;
  bool havePoints = false;
  std::vector<Polyline> polylines;
  for (std::string_view line = text.nextLine(); !line.empty(); line = text.nextLine()) {
    std::vector<std::string> header = words(line);
    header[0] = upper(header[0]);
    if (header[0] == "POINT_DATA" || header[0] == "CELL_DATA") break;
    if (header[0] == "POINTS") {
      if (header.size() != 3) text.error("expected 'POINTS n type'");
      const std::size_t n = count(text, header[1], "the point count");
      const std::vector<double> xyz = text.values(3 * n, upper(header[2]), "POINTS");
      points.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        points[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
        if (!std::isfinite(points[i].x + points[i].y + points[i].z)) text.error("POINTS: point ", i, " is not finite");
      }
      havePoints = true;
    } else if (header[0] == "LINES" || header[0] == "VERTICES" || header[0] == "POLYGONS" ||
               header[0] == "TRIANGLE_STRIPS") {
      const std::vector<std::vector<double>> cells = readCells(text, header);
      if (header[0] != "LINES") continue;
      if (!havePoints) text.error("LINES come before POINTS");
      for (std::size_t c = 0; c < cells.size(); ++c) {
        Polyline polyline;
        for (double index : cells[c]) {
          if (!(index >= 0.0 && index < double(points.size()))) {
            text.error("LINES: cell ", c, " names point ", index, ", the file has ", points.size());
          }
          polyline.points.push_back(points[std::size_t(index)]);
        }
        polylines.push_back(std::move(polyline));
      }
    } else {
      text.error("unexpected '", header[0], "' (expected POINTS, LINES, VERTICES, POLYGONS, TRIANGLE_STRIPS, ",
                 "POINT_DATA or CELL_DATA)");
    }
  }
  if (polylines.empty()) fail(name, ": holds no LINES");
  return polylines;
}

}  // namespace voltra::io
