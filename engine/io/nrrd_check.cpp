#include "io/nrrd_check.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>

#include "core/error.hpp"
#include "io/byte_stream.hpp"
#include "io/text_fields.hpp"
#include "io/volume_limits.hpp"

namespace voltra::io {
namespace {

std::string lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

}  // namespace

NrrdStreamLocation parseNrrdStreamLocation(std::string_view head) {
  if (head.substr(0, 4) != "NRRD") fail("not a NRRD header (no \"NRRD\" magic)");
  NrrdStreamLocation location;
  std::size_t position = 0;
  bool first = true;
  bool ended = false;
  while (position < head.size()) {
    const std::size_t newline = head.find('\n', position);
    if (newline == std::string_view::npos) break;  // the header is longer than what we read
    std::string_view line = head.substr(position, newline - position);
    position = newline + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (first) {
      first = false;
      continue;  // the magic line
    }
    if (line.empty()) {
      ended = true;
      break;
    }
    if (line.front() == '#') continue;
    // "key: value" fields; "key:=value" lines are key/value pairs that change nothing here.
    const std::size_t colon = line.find(": ");
    if (colon == std::string_view::npos || line.find(":=") < colon) continue;
    const std::string key = lower(trim(line.substr(0, colon)));
    const std::string_view value = trim(line.substr(colon + 2));
    if (key == "encoding") {
      const std::string encoding = lower(value);
      location.gzip = encoding == "gzip" || encoding == "gz";
    } else if (key == "data file" || key == "datafile") {
      location.dataFile = std::string(value);
      if (value.find(' ') != std::string_view::npos || value.find('%') != std::string_view::npos ||
          lower(value) == "list") {
        location.checkable = false;
      }
    } else if (key == "line skip" || key == "lineskip" || key == "byte skip" || key == "byteskip") {
      if (value != "0") location.checkable = false;
    }
  }
  if (location.dataFile.empty()) {
    if (!ended) location.checkable = false;  // no end of header in what was read
    location.offset = position;
  }
  return location;
}

void checkNrrdCompressedData(const std::filesystem::path& header, std::uint64_t neededBytes) {
  std::ifstream in(header, std::ios::binary);
  std::string head(64 * 1024, '\0');
  in.read(head.data(), std::streamsize(head.size()));
  head.resize(std::size_t(in.gcount()));
  NrrdStreamLocation location;
  try {
    location = parseNrrdStreamLocation(head);
  } catch (const Error& error) {
    fail("NRRD file ", quoted(header), ": ", error.what());
  }
  if (!location.gzip || !location.checkable) return;
  std::filesystem::path data = header;
  if (!location.dataFile.empty()) {
    data = std::filesystem::path(location.dataFile);
    if (data.is_relative()) data = header.parent_path() / data;
    requireFile(data, concat("data file of ", quoted(header)));
  }
  InflateReader stream(data, location.offset);
  const std::uint64_t bytes = stream.drain();
  if (bytes < neededBytes) {
    fail("NRRD file ", quoted(header), ": the gzip data holds ", bytes, " bytes, but the header's sizes need ",
         neededBytes, " (the file is truncated or its header is wrong)");
  }
}

}  // namespace voltra::io
