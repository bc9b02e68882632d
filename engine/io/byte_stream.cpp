#include "io/byte_stream.hpp"

#include <algorithm>
#include <limits>

#include <zlib.h>

#include "core/error.hpp"
#include "io/volume_limits.hpp"

namespace voltra::io {

struct InflateReader::Stream {
  z_stream z{};
};

namespace {

constexpr std::size_t kInputChunk = 1u << 20;
// 15 window bits + 32: accept a zlib or a gzip header, whichever the stream has.
constexpr int kAutoHeader = 15 + 32;

std::string zlibMessage(const z_stream& z, int code) {
  if (z.msg) return z.msg;
  switch (code) {
    case Z_DATA_ERROR: return "invalid compressed data";
    case Z_MEM_ERROR: return "out of memory";
    case Z_BUF_ERROR: return "no progress possible";
    case Z_NEED_DICT: return "a preset dictionary is needed";
    default: return concat("zlib error ", code);
  }
}

}  // namespace

InflateReader::InflateReader(const std::filesystem::path& file, std::uint64_t offset)
    : file_(file), in_(file, std::ios::binary), stream_(std::make_unique<Stream>()), input_(kInputChunk) {
  if (!in_) fail("cannot open ", quoted(file));
  in_.seekg(std::streamoff(offset));
  if (!in_) fail(quoted(file), ": the compressed data should start at byte ", offset, ", past the end of the file");
  const int code = inflateInit2(&stream_->z, kAutoHeader);
  if (code != Z_OK) fail(quoted(file), ": cannot start decompression: ", zlibMessage(stream_->z, code));
}

InflateReader::~InflateReader() { inflateEnd(&stream_->z); }

std::size_t InflateReader::read(std::span<std::byte> out) {
  z_stream& z = stream_->z;
  std::size_t written = 0;
  while (written < out.size() && !ended_) {
    if (z.avail_in == 0) {
      in_.read(reinterpret_cast<char*>(input_.data()), std::streamsize(input_.size()));
      const std::streamsize got = in_.gcount();
      if (got <= 0) {
        fail(quoted(file_), ": the compressed data is truncated (the stream ends after ", produced_ + written,
             " bytes without its end marker)");
      }
      z.next_in = input_.data();
      z.avail_in = static_cast<uInt>(got);
    }
    const std::size_t want = std::min<std::size_t>(out.size() - written, std::numeric_limits<uInt>::max());
    z.next_out = reinterpret_cast<Bytef*>(out.data() + written);
    z.avail_out = static_cast<uInt>(want);
    const int code = inflate(&z, Z_NO_FLUSH);
    written += want - z.avail_out;
    if (code == Z_STREAM_END) {
      // Another gzip member may follow (concatenated .gz files are one stream to gzip -d).
      if (z.avail_in == 0 && in_.peek() != std::char_traits<char>::eof()) {
        in_.read(reinterpret_cast<char*>(input_.data()), std::streamsize(input_.size()));
        z.next_in = input_.data();
        z.avail_in = static_cast<uInt>(in_.gcount());
      }
      if (z.avail_in >= 2 && z.next_in[0] == 0x1f && z.next_in[1] == 0x8b) {
        inflateReset(&z);
      } else {
        ended_ = true;  // trailing bytes after the stream are ignored, as gzip does
      }
    } else if (code != Z_OK && !(code == Z_BUF_ERROR && z.avail_in == 0)) {
      fail(quoted(file_), ": corrupt compressed data after ", produced_ + written,
           " bytes (zlib: ", zlibMessage(z, code), ")");
    }
  }
  produced_ += written;
  return written;
}

void ByteStream::readExactly(std::span<std::byte> out, const std::string& what) {
  const std::uint64_t before = produced_;
  const std::size_t got = read(out);
  if (got != out.size()) {
    fail(name(), ": the data ends after ", before + got, " bytes, but ", what, " needs ", before + out.size(),
         " (the file is truncated or its header is wrong)");
  }
}

FileStream::FileStream(const std::filesystem::path& file, std::uint64_t offset)
    : file_(file), in_(file, std::ios::binary) {
  if (!in_) fail("cannot open ", quoted(file));
  in_.seekg(std::streamoff(offset));
  if (!in_) fail(quoted(file), ": cannot seek to byte ", offset);
}

std::size_t FileStream::read(std::span<std::byte> out) {
  std::size_t written = 0;
  constexpr std::size_t kChunk = 64u << 20;
  while (written < out.size() && in_) {
    const std::size_t want = std::min(kChunk, out.size() - written);
    in_.read(reinterpret_cast<char*>(out.data() + written), std::streamsize(want));
    written += std::size_t(in_.gcount());
    if (std::size_t(in_.gcount()) != want) break;
  }
  produced_ += written;
  return written;
}

std::string FileStream::name() const { return quoted(file_); }

std::string InflateReader::name() const { return quoted(file_) + " (compressed)"; }

std::unique_ptr<ByteStream> openByteStream(const std::filesystem::path& file, std::uint64_t offset, bool compressed) {
  if (compressed) return std::make_unique<InflateReader>(file, offset);
  return std::make_unique<FileStream>(file, offset);
}

void ByteStream::skip(std::uint64_t bytes, const std::string& what) {
  std::vector<std::byte> scratch(std::min<std::uint64_t>(bytes, 1u << 20));
  while (bytes > 0) {
    const std::size_t n = std::min<std::uint64_t>(bytes, scratch.size());
    readExactly(std::span(scratch.data(), n), what);
    bytes -= n;
  }
}

std::uint64_t InflateReader::drain() {
  std::vector<std::byte> scratch(1u << 20);
  const std::uint64_t before = produced_;
  while (!ended_) read(scratch);
  return produced_ - before;
}

void inflateExactly(std::span<const std::byte> compressed, std::span<std::byte> out, const std::string& what) {
  z_stream z{};
  if (inflateInit2(&z, kAutoHeader) != Z_OK) fail(what, ": cannot start decompression");
  struct End {
    z_stream* z;
    ~End() { inflateEnd(z); }
  } end{&z};
  if (compressed.size() > std::numeric_limits<uInt>::max() || out.size() > std::numeric_limits<uInt>::max()) {
    fail(what, ": a compressed block above 4 GiB");
  }
  z.next_in = reinterpret_cast<Bytef*>(const_cast<std::byte*>(compressed.data()));
  z.avail_in = static_cast<uInt>(compressed.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  const int code = inflate(&z, Z_FINISH);
  if (code == Z_STREAM_END && z.avail_out == 0) return;
  if (code == Z_STREAM_END) fail(what, ": decompresses to ", out.size() - z.avail_out, " bytes, expected ", out.size());
  if (code == Z_BUF_ERROR && z.avail_out == 0)
    fail(what, ": decompresses to more than the expected ", out.size(), " bytes");
  if (code == Z_BUF_ERROR) fail(what, ": the compressed data is truncated");
  fail(what, ": corrupt compressed data (zlib: ", zlibMessage(z, code), ")");
}

namespace {
constexpr std::size_t kVoxelChunkBytes = 64u << 20;
}  // namespace

std::uint64_t readVoxelsScratchBytes(const SampleLayout& layout, VoxelType target, std::uint64_t dataBytes) {
  return convertibleInPlace(layout, target)
             ? 0
             : std::min<std::uint64_t>(dataBytes, kVoxelChunkBytes + layout.voxelBytes());
}

void readVoxels(ByteStream& stream, const SampleLayout& layout, Volume& volume, const std::string& what) {
  const std::size_t voxelBytes = layout.voxelBytes();
  const std::uint64_t total = std::uint64_t(volume.voxelCount()) * voxelBytes;
  if (convertibleInPlace(layout, volume.type())) {
    stream.readExactly(volume.bytes().first(std::size_t(total)), what);
    convertInPlace(layout, volume);
    return;
  }
  const std::size_t voxelsPerChunk = std::max<std::size_t>(1, kVoxelChunkBytes / voxelBytes);
  std::vector<std::byte> chunk(std::size_t(std::min<std::uint64_t>(total, std::uint64_t(voxelsPerChunk) * voxelBytes)));
  for (std::size_t first = 0; first < volume.voxelCount(); first += voxelsPerChunk) {
    const std::size_t count = std::min(voxelsPerChunk, volume.voxelCount() - first);
    const auto bytes = std::span(chunk.data(), count * voxelBytes);
    stream.readExactly(bytes, what);
    convertSamples(bytes, layout, volume, first);
  }
}

bool isGzipFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  unsigned char magic[2] = {0, 0};
  in.read(reinterpret_cast<char*>(magic), 2);
  return in.gcount() == 2 && magic[0] == 0x1f && magic[1] == 0x8b;
}

}  // namespace voltra::io
