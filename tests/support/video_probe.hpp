// Reads a video back through libavformat and libavcodec, independently of the writer:
// the stream's size, frame rate and duration as the container states them, the frames a
// decoder gets out of it, and each frame as RGBA8 (libswscale, BT.601 limited range).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace voltra::test {

struct VideoProbe {
  std::string codec;  // the decoder's name, e.g. "h264"
  std::string pixelFormat;
  int width = 0;
  int height = 0;
  double fps = 0.0;                        // the stream's average frame rate
  double durationSeconds = 0.0;            // the stream's duration
  int64_t streamFrames = 0;                // nb_frames as the container states it
  int decodedFrames = 0;                   // frames the decoder produced
  std::vector<std::vector<uint8_t>> rgba;  // per decoded frame, width * height * 4
};

// Throws std::runtime_error naming the libav call that failed.
VideoProbe probeVideo(const std::filesystem::path& path);

}  // namespace voltra::test
