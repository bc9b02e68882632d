#include "frame_progress.hpp"

#include "study/progress.hpp"

namespace voltra::app {

FrameProgress::FrameProgress(int frames, bool interactive, std::FILE* out)
    : frames_(frames), interactive_(interactive), out_(out) {}

std::string FrameProgress::status(int done, int frames, double elapsedMs) {
  const double perFrame = done > 0 ? elapsedMs / done : 0.0;
  char text[128];
  std::snprintf(text, sizeof(text), "%d/%d frames, %.0f ms per frame, %s left", done, frames, perFrame,
                formatDuration(remainingSeconds(elapsedMs / 1000.0, done, frames)).c_str());
  return text;
}

void FrameProgress::frameDone(int done, double elapsedMs) {
  if (interactive_) {
    std::string line = progressBar(double(done) / frames_, 24) + " " + status(done, frames_, elapsedMs);
    const std::size_t width = line.size();
    if (width < lastWidth_) line += std::string(lastWidth_ - width, ' ');  // erase a longer previous line
    lastWidth_ = width;
    std::fprintf(out_, "\r%s", line.c_str());
  } else if (long(done) * 10 / frames_ > long(done - 1) * 10 / frames_) {
    std::fprintf(out_, "voltra animate: %s\n", status(done, frames_, elapsedMs).c_str());
  }
  std::fflush(out_);
}

FrameProgress::~FrameProgress() { finish(); }

void FrameProgress::finish() {
  if (finished_) return;
  finished_ = true;
  if (interactive_ && lastWidth_ > 0) std::fprintf(out_, "\n");
  std::fflush(out_);
}

}  // namespace voltra::app
