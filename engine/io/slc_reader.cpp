#include "io/slc_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/volume_limits.hpp"

namespace voltra::io {
namespace {

constexpr int kMagic = 11111;

// The next whitespace-separated word of the text header (at most 64 characters).
std::string word(std::istream& in, const char* field) {
  std::string text;
  char c;
  while (in.get(c) && std::isspace(static_cast<unsigned char>(c))) {
  }
  if (!in) fail("the header ends before its ", field);
  text += c;
  while (in.peek() != std::char_traits<char>::eof() && !std::isspace(in.peek()) && in.peek() != 'X') {
    if (text.size() == 64) fail("the header's ", field, " is not a number");
    text += char(in.get());
  }
  return text;
}

template <typename T>
T number(std::istream& in, const char* field) {
  const std::string text = word(in, field);
  T value{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size())
    fail("the header's ", field, " is \"", text, "\", not a number");
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(value)) fail("the header's ", field, " is not finite");
  }
  return value;
}

// "X" ends the icon's size and each compressed slice's size; whitespace may come before it.
void marker(std::istream& in, const std::string& what) {
  char c;
  while (in.get(c) && std::isspace(static_cast<unsigned char>(c))) {
  }
  if (!in || c != 'X') fail("expected the \"X\" after ", what);
}

// One run-length encoded slice: a control byte c holds the run's length (c & 0x7f, 0 ends
// the slice); with its high bit set that many literal bytes follow, else one byte to repeat.
void decodeRuns(const std::vector<unsigned char>& in, std::uint8_t* out, std::size_t size, std::int64_t slice) {
  std::size_t i = 0, written = 0;
  while (i < in.size()) {
    const unsigned char control = in[i++];
    const std::size_t run = control & 0x7f;
    if (run == 0) break;
    if (run > size - written)
      fail("slice ", slice, ": its runs decode to more than the slice's ", size, " bytes (corrupt data)");
    if (control & 0x80) {
      if (run > in.size() - i) fail("slice ", slice, ": a run of ", run, " bytes is cut off by the slice's end");
      std::copy_n(in.data() + i, run, out + written);
      i += run;
    } else {
      if (i == in.size()) fail("slice ", slice, ": a repeated run is cut off by the slice's end");
      std::fill_n(out + written, run, in[i++]);
    }
    written += run;
  }
  if (written != size) fail("slice ", slice, ": its runs decode to ", written, " of the slice's ", size, " bytes");
}

}  // namespace

SlcHeader parseSlcHeader(std::istream& in) {
  SlcHeader h;
  const long magic = number<long>(in, "magic number");
  if (magic != kMagic) fail("the magic number is ", magic, ", not ", kMagic, " (not an SLC file)");
  const char* axes[] = {"x size", "y size", "z size"};
  for (int i = 0; i < 3; ++i) {
    h.dims[i] = number<std::int64_t>(in, axes[i]);
    if (h.dims[i] < 1 || h.dims[i] > (std::int64_t(1) << 31) - 1)
      fail("the header's ", axes[i], " is ", h.dims[i], " (1 to 2^31 - 1)");
  }
  const int bits = number<int>(in, "bits per voxel");
  if (bits != 8) fail("the header gives ", bits, " bits per voxel; SLC holds 8-bit voxels");
  const char* spacing[] = {"x spacing", "y spacing", "z spacing"};
  for (int i = 0; i < 3; ++i) h.spacing[i] = number<double>(in, spacing[i]);
  h.unitType = number<int>(in, "unit type");
  number<int>(in, "data origin");
  number<int>(in, "data modification");
  h.compression = number<int>(in, "compression");
  if (h.compression != 0 && h.compression != 1)
    fail("compression ", h.compression, " is not supported (0, raw, and 1, run-length, are)");
  h.iconWidth = number<int>(in, "icon width");
  h.iconHeight = number<int>(in, "icon height");
  if (h.iconWidth < 0 || h.iconHeight < 0 || h.iconWidth > 4096 || h.iconHeight > 4096)
    fail("the icon's size ", h.iconWidth, "x", h.iconHeight, " is out of range (0 to 4096)");
  marker(in, "the icon's size");
  // The icon: red, green and blue planes of width x height bytes, for file browsers.
  const std::streamoff icon = std::streamoff(3) * h.iconWidth * h.iconHeight;
  in.ignore(icon);
  if (in.gcount() != icon) fail("the file ends inside the icon (", icon, " bytes)");
  return h;
}

void readSlcSlices(std::istream& in, const SlcHeader& header, Volume& volume) {
  const std::size_t plane = std::size_t(header.dims[0]) * std::size_t(header.dims[1]);
  std::uint8_t* out = volume.as<uint8_t>().data();
  std::vector<unsigned char> runs;
  const std::streamoff start = in.tellg();
  in.seekg(0, std::ios::end);
  const std::streamoff end = in.tellg();
  in.seekg(start);
  if (start < 0 || end < start) fail("cannot tell the size of the file");
  for (std::int64_t z = 0; z < header.dims[2]; ++z) {
    std::uint8_t* slice = out + std::size_t(z) * plane;
    if (header.compression == 0) {
      in.read(reinterpret_cast<char*>(slice), std::streamsize(plane));
      if (std::size_t(in.gcount()) != plane)
        fail("the file ends inside slice ", z, " of ", header.dims[2], " (the file is truncated)");
      continue;
    }
    const auto size = number<std::int64_t>(in, "compressed slice size");
    // A run of 1 byte needs 2; a slice cannot take more than that, plus its end marker.
    if (size < 1 || std::uint64_t(size) > 2 * std::uint64_t(plane) + 1)
      fail("slice ", z, ": a compressed size of ", size, " bytes for ", plane, " voxels");
    marker(in, concat("slice ", z, "'s size"));
    if (size > end - in.tellg())
      fail("slice ", z, " of ", header.dims[2], " needs ", size, " bytes, but the file ends before (it is truncated)");
    runs.resize(std::size_t(size));
    in.read(reinterpret_cast<char*>(runs.data()), std::streamsize(size));
    if (in.gcount() != size) fail("the file ends inside slice ", z, " of ", header.dims[2], " (the file is truncated)");
    decodeRuns(runs, slice, plane, z);
  }
}

LoadedVolume readSlc(const std::filesystem::path& file, const ReadOptions& options) {
  requireFile(file);
  pickComponent(file, 1, options);
  std::ifstream in(file, std::ios::binary);
  const std::string where = concat("SLC file ", quoted(file), ": ");
  try {
    const SlcHeader header = parseSlcHeader(in);
    const std::uint64_t plane = std::uint64_t(header.dims[0]) * std::uint64_t(header.dims[1]);
    Volume volume = allocateVolume(file, header.dims, VoxelType::kUint8,
                                   header.compression ? std::min<std::uint64_t>(plane, std::uint64_t(1) << 40) * 2 : 0);
    readSlcSlices(in, header, volume);
    volume.spacing = header.spacing;
    volume.origin = -0.5 * header.spacing;  // point 0 at the origin, as VTK reads it
    LoadedVolume loaded{std::move(volume), 0, {}};
    loaded.info.format = header.compression ? "VTK SLC (run-length)" : "VTK SLC";
    loaded.info.fileType = "uint8";
    return loaded;
  } catch (const Error& error) {
    const std::string message = error.what();
    if (message.find(quoted(file)) != std::string::npos) throw;
    fail(where, message);
  }
}

}  // namespace voltra::io
