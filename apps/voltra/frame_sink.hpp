// Where `voltra animate` writes its frames: an MP4 (io/video_writer.hpp), or numbered images
// through the image writer from a name with one printf-style %d (frames_%04d.png). A run
// that fails leaves nothing: the video's temporary file goes, and so do the images written.
#pragma once

#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "io/video_writer.hpp"

namespace voltra::app {

// A name with one %d, %Nd or %0Nd (N < 10) and no other %: frame i's path.
struct FramePattern {
  std::string prefix;
  std::string suffix;
  int width = 0;  // digits at least
  bool zeroPad = false;

  std::filesystem::path path(int index) const;
};

// Throws unless `output` is such a name (naming it and what is wrong).
FramePattern parseFramePattern(const std::string& output);

// Throws unless `output` is a video (.mp4 in a folder that exists) or a pattern of images
// voltra writes (type and folder), before anything is rendered.
void checkFrameOutput(const std::string& output);

class FrameSink {
 public:
  // Checks the output before anything renders: .mp4 (its folder), or a pattern whose
  // frames are images voltra writes. A video opens its temporary file here.
  FrameSink(const std::string& output, int width, int height, double fps);
  ~FrameSink();
  FrameSink(const FrameSink&) = delete;
  FrameSink& operator=(const FrameSink&) = delete;

  // Frame `index` (in order from 0), premultiplied RGBA floats as the renderer gives them.
  void add(int index, std::span<const float> rgba);
  // Closes the video and keeps what was written.
  void finish();

  bool isVideo() const { return video_ != nullptr; }
  // Bits per channel of the frames as written (8 for video).
  int bits() const;
  // "libx264" or "mpeg4" for a video; empty for images.
  std::string encoder() const;

 private:
  std::string output_;
  int width_ = 0, height_ = 0;
  std::unique_ptr<io::VideoWriter> video_;
  FramePattern pattern_;
  std::vector<std::filesystem::path> written_;
  bool finished_ = false;
};

}  // namespace voltra::app
