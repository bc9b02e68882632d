#include "frame_sink.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "core/error.hpp"
#include "io/image_writer.hpp"

namespace voltra::app {
namespace {

namespace fs = std::filesystem;

bool isVideoName(const std::string& output) {
  std::string ext = fs::path(output).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".mp4";
}

[[noreturn]] void refusePattern(const std::string& output, const std::string& why) {
  fail("output '", output, "': ", why,
       " (a sequence of images is named with one %d for the frame number, e.g. frames_%04d.png; a video ends in "
       ".mp4)");
}

}  // namespace

fs::path FramePattern::path(int index) const {
  char digits[32];
  std::snprintf(digits, sizeof(digits), zeroPad ? "%0*d" : "%*d", width, index);
  return prefix + digits + suffix;
}

FramePattern parseFramePattern(const std::string& output) {
  const std::size_t percent = output.find('%');
  if (percent == std::string::npos) refusePattern(output, "no %d for the frame number");
  if (output.find('%', percent + 1) != std::string::npos) refusePattern(output, "more than one %");
  FramePattern pattern;
  std::size_t i = percent + 1;
  if (i < output.size() && output[i] == '0') {
    pattern.zeroPad = true;
    ++i;
  }
  if (i < output.size() && std::isdigit(static_cast<unsigned char>(output[i]))) pattern.width = output[i++] - '0';
  if (i >= output.size() || output[i] != 'd') {
    const std::size_t end = std::min(i + 1, output.size());
    refusePattern(output, "'" + output.substr(percent, end - percent) + "' is not %d, %4d or %04d");
  }
  pattern.prefix = output.substr(0, percent);
  pattern.suffix = output.substr(i + 1);
  if (pattern.suffix.find('/') != std::string::npos) refusePattern(output, "the %d is in a folder's name");
  return pattern;
}

void checkFrameOutput(const std::string& output) {
  if (isVideoName(output)) {
    io::checkVideoPath(output);
  } else {
    io::checkImagePath(parseFramePattern(output).path(0));  // the type and the folder
  }
}

FrameSink::FrameSink(const std::string& output, int width, int height, double fps)
    : output_(output), width_(width), height_(height) {
  if (isVideoName(output)) {
    video_ = std::make_unique<io::VideoWriter>(output, width, height, io::VideoOptions{.fps = fps});
    return;
  }
  pattern_ = parseFramePattern(output);
  io::checkImagePath(pattern_.path(0));  // the type and the folder
}

FrameSink::~FrameSink() {
  if (finished_) return;
  for (const fs::path& path : written_) {
    std::error_code ec;
    fs::remove(path, ec);
  }
}

void FrameSink::add(int index, std::span<const float> rgba) {
  if (video_) {
    video_->addFrame(rgba);
    return;
  }
  const fs::path path = pattern_.path(index);
  io::writeImage(path, width_, height_, rgba);
  written_.push_back(path);
}

void FrameSink::finish() {
  if (video_) video_->finish();
  finished_ = true;
}

int FrameSink::bits() const { return video_ ? 8 : io::imageBits(pattern_.path(0)); }

std::string FrameSink::encoder() const { return video_ ? video_->encoderName() : std::string(); }

}  // namespace voltra::app
