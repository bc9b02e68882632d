#include "io/memory_probe.hpp"

#include <fstream>
#include <string>

namespace voltra::io {
namespace {

std::uint64_t statusField(const char* key) {
  std::ifstream status("/proc/self/status");
  std::string line;
  const std::string prefix = std::string(key) + ":";
  while (std::getline(status, line)) {
    if (line.rfind(prefix, 0) == 0) return std::stoull(line.substr(prefix.size())) * 1024;  // "VmHWM:   1234 kB"
  }
  return 0;
}

}  // namespace

PeakMemoryProbe::PeakMemoryProbe() {
  // "5" resets the peak RSS (Linux >= 4.0, proc(5)); without it the peak may predate us.
  std::ofstream("/proc/self/clear_refs") << "5";
  startRss_ = statusField("VmRSS");
}

std::uint64_t PeakMemoryProbe::peakBytes() const { return statusField("VmHWM"); }

std::uint64_t PeakMemoryProbe::peakGrowthBytes() const {
  const std::uint64_t peak = peakBytes();
  return peak > startRss_ ? peak - startRss_ : 0;
}

}  // namespace voltra::io
