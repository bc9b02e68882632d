// CSV polylines: rows `line_id,x,y,z` in world coordinates, an optional header naming those
// four columns, blank lines and lines starting with '#' skipped. A polyline is the rows of one
// id in file order; polylines in the order their ids first appear.
#include <charconv>
#include <cmath>
#include <map>

#include "core/error.hpp"
#include "io/polyline_reader.hpp"
#include "io/text_fields.hpp"

namespace voltra::io {
namespace {

std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(
        trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

bool parseNumber(std::string_view field, double& value) {
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  return error == std::errc() && end == field.data() + field.size() && !field.empty();
}

bool isHeader(const std::vector<std::string_view>& fields) {
  static const char* kNames[4] = {"line_id", "x", "y", "z"};
  if (fields.size() != 4) return false;
  for (int i = 0; i < 4; ++i) {
    if (fields[i].size() != std::string_view(kNames[i]).size()) return false;
    for (std::size_t c = 0; c < fields[i].size(); ++c) {
      if (std::tolower(static_cast<unsigned char>(fields[i][c])) != kNames[i][c]) return false;
    }
  }
  return true;
}

}  // namespace

std::vector<Polyline> parsePolylinesCsv(std::string_view text, const std::string& name) {
  std::vector<Polyline> polylines;
  std::map<std::string, std::size_t, std::less<>> polylineOfId;
  bool firstRow = true;
  std::size_t lineNumber = 0;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t newline = text.find('\n', start);
    const std::string_view line =
        trim(text.substr(start, newline == std::string_view::npos ? std::string_view::npos : newline - start));
    start = newline == std::string_view::npos ? text.size() : newline + 1;
    ++lineNumber;
    if (line.empty() || line.front() == '#') continue;
    const std::vector<std::string_view> fields = splitFields(line);
    const bool header = firstRow && isHeader(fields);
    firstRow = false;
    if (header) continue;
    if (fields.size() != 4) {
      fail(name, ": line ", lineNumber, ": expected 4 comma-separated fields line_id,x,y,z, got ", fields.size());
    }
    if (fields[0].empty()) fail(name, ": line ", lineNumber, ": the line_id is empty");
    glm::dvec3 point;
    for (int axis = 0; axis < 3; ++axis) {
      if (!parseNumber(fields[axis + 1], point[axis]) || !std::isfinite(point[axis])) {
        fail(name, ": line ", lineNumber, ": ", "xyz"[axis], " is not a finite number: '", fields[axis + 1], "'");
      }
    }
    auto [entry, added] = polylineOfId.try_emplace(std::string(fields[0]), polylines.size());
    if (added) polylines.emplace_back();
    polylines[entry->second].points.push_back(point);
  }
  if (polylines.empty()) fail(name, ": holds no rows line_id,x,y,z");
  return polylines;
}

}  // namespace voltra::io
