// Progress of a long study on stderr: a bar redrawn in place with '\r' when stderr is a
// terminal, else one line per finished configuration (logs stay readable). The estimate
// of the time left weights each configuration by its expected cost (samples go as
// 1 / step), since a study's last configurations are often its slowest.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace voltra::app {

// "1:05", "12:00", "1:02:03"; "-" for an unknown (negative or non-finite) duration.
std::string formatDuration(double seconds);
// "[#####.....]" `width` characters between the brackets, `fraction` in [0, 1] filled.
std::string progressBar(double fraction, int width);
// Seconds left, from the time spent on the work done: elapsed * remaining / done.
double remainingSeconds(double elapsedSeconds, double doneWeight, double totalWeight);

class Progress {
 public:
  // `weights`: the expected relative cost of each item.
  Progress(std::vector<double> weights, bool interactive, std::FILE* out = stderr);
  static bool stderrIsTerminal();

  void begin(std::size_t index, const std::string& label);
  void end(std::size_t index, const std::string& summary);
  void finish();

 private:
  std::string status(std::size_t done) const;

  std::vector<double> weights_;
  bool interactive_;
  std::FILE* out_;
  double doneWeight_ = 0.0;
  double totalWeight_ = 0.0;
  std::size_t done_ = 0;
  double startSeconds_ = 0.0;
  std::size_t lastWidth_ = 0;
};

}  // namespace voltra::app
