// Reading voxel bytes from plain files and from gzip and zlib streams (zlib's inflate, the header detected) with every
// failure a voltra::Error naming the file: corrupt data, a failed checksum and a stream
// that ends early are all refused, never returned as zeros. Concatenated gzip members
// (pigz, bgzip) are read as one stream.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "io/sample_type.hpp"

namespace voltra::io {

// A forward-only source of bytes: a plain file or a decompressed stream.
class ByteStream {
 public:
  virtual ~ByteStream() = default;
  // Fills `out` unless the data ends first; returns the bytes written.
  virtual std::size_t read(std::span<std::byte> out) = 0;
  // Fills `out` or throws "<file>: the data ends after N bytes, but <what> needs M".
  void readExactly(std::span<std::byte> out, const std::string& what);
  void skip(std::uint64_t bytes, const std::string& what);
  // Called after the last voxel: a compressed stream is read to its end so that its
  // checksum is verified (a corrupt byte inside the voxels is otherwise never noticed).
  // Returns the bytes that followed (0 for plain files).
  virtual std::uint64_t finish() { return 0; }
  std::uint64_t produced() const { return produced_; }

 protected:
  virtual std::string name() const = 0;
  std::uint64_t produced_ = 0;
};

// A plain file from `offset` on.
class FileStream : public ByteStream {
 public:
  FileStream(const std::filesystem::path& file, std::uint64_t offset);
  std::size_t read(std::span<std::byte> out) override;

 private:
  std::string name() const override;
  std::filesystem::path file_;
  std::ifstream in_;
};

class InflateReader : public ByteStream {
 public:
  // The stream starts `offset` bytes into `file`.
  InflateReader(const std::filesystem::path& file, std::uint64_t offset);
  ~InflateReader();
  InflateReader(const InflateReader&) = delete;
  InflateReader& operator=(const InflateReader&) = delete;

  std::size_t read(std::span<std::byte> out) override;
  std::uint64_t finish() override { return drain(); }
  // Reads and checks the rest of the stream; returns how many bytes it held.
  std::uint64_t drain();
  bool ended() const { return ended_; }

 private:
  std::string name() const override;
  struct Stream;
  std::filesystem::path file_;
  std::ifstream in_;
  std::unique_ptr<Stream> stream_;
  std::vector<unsigned char> input_;
  bool ended_ = false;
};

// A plain or a compressed (gzip or zlib) stream of `file` from `offset` on.
std::unique_ptr<ByteStream> openByteStream(const std::filesystem::path& file, std::uint64_t offset, bool compressed);

// Reads every voxel of `volume` from `stream` as samples of `layout`, in the volume's own
// buffer when the conversion allows it (no second copy), else through a 64 MiB chunk.
void readVoxels(ByteStream& stream, const SampleLayout& layout, Volume& volume, const std::string& what);
// The bytes readVoxels needs besides the volume.
std::uint64_t readVoxelsScratchBytes(const SampleLayout& layout, VoxelType target, std::uint64_t dataBytes);

// One zlib or gzip stream held in memory, inflated into exactly `out.size()` bytes.
// `what` names the data in errors ("'file.vti': block 3").
void inflateExactly(std::span<const std::byte> compressed, std::span<std::byte> out, const std::string& what);

// True when the file starts with the gzip magic bytes 1f 8b.
bool isGzipFile(const std::filesystem::path& file);

}  // namespace voltra::io
