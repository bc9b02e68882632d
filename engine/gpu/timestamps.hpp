// GPU time of recorded work from timestamp queries: begin/end pairs around passes,
// read after the submission finished, converted with the device's timestampPeriod.
#pragma once

#include <string>
#include <vector>

#include "gpu/vk.hpp"

namespace voltra::gpu {

class Context;

class GpuTimer {
 public:
  GpuTimer(Context& context, uint32_t maxIntervals);

  void reset();  // host-side reset; call before recording a new frame
  // Records the start (top of pipe) and end (bottom of pipe) of interval `index`.
  void begin(const vk::raii::CommandBuffer& cmd, uint32_t index) const;
  void end(const vk::raii::CommandBuffer& cmd, uint32_t index) const;
  // Milliseconds of interval `index`; waits for the results.
  double milliseconds(uint32_t index) const;

 private:
  Context& context_;
  uint32_t maxIntervals_;
  vk::raii::QueryPool pool_{nullptr};
  double periodNs_;
  uint64_t validMask_;
};

}  // namespace voltra::gpu
