// Progress of `voltra animate` on stderr: a bar redrawn in place when stderr is a terminal
// (frames done, milliseconds per frame, time left), else a plain line at every tenth of
// the frames, so that logs stay readable.
#pragma once

#include <cstdio>
#include <string>

namespace voltra::app {

class FrameProgress {
 public:
  FrameProgress(int frames, bool interactive, std::FILE* out = stderr);
  // Ends a bar left unfinished (a failed run), so that the error starts its own line.
  ~FrameProgress();
  FrameProgress(const FrameProgress&) = delete;
  FrameProgress& operator=(const FrameProgress&) = delete;

  // After frame `done` - 1 (done frames so far), which took `elapsedMs` in all.
  void frameDone(int done, double elapsedMs);
  // Ends the bar's line.
  void finish();

  // "12/100 frames, 85 ms per frame, 0:07 left"
  static std::string status(int done, int frames, double elapsedMs);

 private:
  int frames_;
  bool interactive_;
  std::FILE* out_;
  std::size_t lastWidth_ = 0;
  bool finished_ = false;
};

}  // namespace voltra::app
