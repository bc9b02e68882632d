// Writes frames as an MP4 video through FFmpeg's libraries (libavformat, libavcodec,
// libswscale): H.264 (libx264) where the encoder exists, else MPEG-4 part 2, 4:2:0 at a
// fixed frame rate. Like the image writer it writes to a temporary file beside the target
// and renames it on finish(), so a failed or abandoned video never leaves a file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>

namespace voltra::io {

// Throws unless `path` ends in .mp4, its folder exists and it is not a folder.
void checkVideoPath(const std::filesystem::path& path);

enum class VideoCodec {
  kAuto,   // H.264 where libavcodec has libx264, else MPEG-4 part 2
  kH264,   // libx264; an error where it is missing
  kMpeg4,  // libavcodec's own MPEG-4 part 2 encoder
};

struct VideoOptions {
  double fps = 30.0;  // fixed frame rate, in (0, 1000]; stored as the nearest fraction
  VideoCodec codec = VideoCodec::kAuto;
};

class VideoWriter {
 public:
  // Frames are `width` x `height` pixels. 4:2:0 needs even sizes: an odd width or height
  // is padded by one column or row repeating the last one, so the video is the size
  // rounded up to even. Opens the temporary file at once, so a path that cannot be written
  // fails here.
  VideoWriter(const std::filesystem::path& path, int width, int height, VideoOptions options = {});
  // Without finish(), removes the temporary file: nothing is left at `path`.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Straight RGBA8, row 0 at the top; alpha is ignored.
  void addFrame(std::span<const uint8_t> rgba);
  // Premultiplied RGBA floats as the renderer and writeImage take them: the colour over
  // black (alpha ignored), clamped to [0, 1] and rounded to 8 bits as a PNG would be.
  void addFrame(std::span<const float> rgba);
  // Flushes the encoder, writes the trailer and renames the file into place.
  void finish();

  // "libx264" or "mpeg4".
  std::string encoderName() const;
  int frameCount() const;
  // The video's size (even).
  int videoWidth() const;
  int videoHeight() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace voltra::io
