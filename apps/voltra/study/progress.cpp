#include "study/progress.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include <unistd.h>

namespace voltra::app {
namespace {

double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "-";
  const long total = std::lround(seconds);
  const long h = total / 3600, m = (total / 60) % 60, s = total % 60;
  char text[32];
  if (h > 0) {
    std::snprintf(text, sizeof(text), "%ld:%02ld:%02ld", h, m, s);
  } else {
    std::snprintf(text, sizeof(text), "%ld:%02ld", m, s);
  }
  return text;
}

std::string progressBar(double fraction, int width) {
  const int filled = int(std::lround(std::clamp(fraction, 0.0, 1.0) * width));
  std::string bar;
  bar.reserve(std::size_t(width) + 2);
  bar.append("[").append(std::size_t(filled), '#').append(std::size_t(width - filled), '.').append("]");
  return bar;
}

double remainingSeconds(double elapsedSeconds, double doneWeight, double totalWeight) {
  if (doneWeight <= 0.0) return -1.0;
  return elapsedSeconds * std::max(totalWeight - doneWeight, 0.0) / doneWeight;
}

Progress::Progress(std::vector<double> weights, bool interactive, std::FILE* out)
    : weights_(std::move(weights)), interactive_(interactive), out_(out), startSeconds_(nowSeconds()) {
  totalWeight_ = std::accumulate(weights_.begin(), weights_.end(), 0.0);
}

bool Progress::stderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

std::string Progress::status(std::size_t done) const {
  const double elapsed = nowSeconds() - startSeconds_;
  return std::to_string(done) + "/" + std::to_string(weights_.size()) + "  elapsed " + formatDuration(elapsed) +
         "  left " + formatDuration(remainingSeconds(elapsed, doneWeight_, totalWeight_));
}

void Progress::begin(std::size_t, const std::string& label) {
  if (!interactive_) return;
  std::string line =
      progressBar(totalWeight_ > 0.0 ? doneWeight_ / totalWeight_ : 0.0, 24) + " " + status(done_) + "  " + label;
  const std::size_t width = line.size();
  if (width < lastWidth_) line += std::string(lastWidth_ - width, ' ');  // erase the longer previous line
  lastWidth_ = width;
  std::fprintf(out_, "\r%s", line.c_str());
  std::fflush(out_);
}

void Progress::end(std::size_t index, const std::string& summary) {
  if (index < weights_.size()) doneWeight_ += weights_[index];
  ++done_;
  if (!interactive_) {
    std::fprintf(out_, "[%s] %s\n", status(done_).c_str(), summary.c_str());
    std::fflush(out_);
  }
}

void Progress::finish() {
  if (!interactive_) return;
  std::string line = progressBar(1.0, 24) + " " + status(done_);
  if (line.size() < lastWidth_) line += std::string(lastWidth_ - line.size(), ' ');
  std::fprintf(out_, "\r%s\n", line.c_str());
  std::fflush(out_);
}

}  // namespace voltra::app
