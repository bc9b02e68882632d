// Peak resident memory of this process around a piece of work (Linux /proc): the load
// benchmark in docs/io.md and `voltra info --json` report it beside the volume's size.
#pragma once

#include <cstdint>

namespace voltra::io {

class PeakMemoryProbe {
 public:
  // Resets the kernel's peak (VmHWM) where allowed, so that the peak seen later belongs
  // to the work that follows, and remembers the resident size now.
  PeakMemoryProbe();
  // Growth of the peak over the resident size at construction, in bytes (0: unknown).
  std::uint64_t peakGrowthBytes() const;
  std::uint64_t peakBytes() const;  // VmHWM now

 private:
  std::uint64_t startRss_ = 0;
};

}  // namespace voltra::io
