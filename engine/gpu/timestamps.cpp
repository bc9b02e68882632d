#include "gpu/timestamps.hpp"

#include "core/error.hpp"
#include "gpu/context.hpp"

namespace voltra::gpu {

GpuTimer::GpuTimer(Context& context, uint32_t maxIntervals)
    : context_(context), maxIntervals_(maxIntervals), periodNs_(context.limits().timestampPeriodNs) {
  pool_ = vk::raii::QueryPool(context.device(), vk::QueryPoolCreateInfo{.queryType = vk::QueryType::eTimestamp,
                                                                        .queryCount = 2 * maxIntervals});
  const uint32_t bits = context.limits().timestampValidBits;
  validMask_ = bits >= 64 ? ~0ull : ((1ull << bits) - 1);
  reset();
}

void GpuTimer::reset() { pool_.reset(0, 2 * maxIntervals_); }

void GpuTimer::begin(const vk::raii::CommandBuffer& cmd, uint32_t index) const {
  cmd.writeTimestamp2(vk::PipelineStageFlagBits2::eTopOfPipe, *pool_, 2 * index);
}

void GpuTimer::end(const vk::raii::CommandBuffer& cmd, uint32_t index) const {
  cmd.writeTimestamp2(vk::PipelineStageFlagBits2::eBottomOfPipe, *pool_, 2 * index + 1);
}

double GpuTimer::milliseconds(uint32_t index) const {
  if (index >= maxIntervals_) fail("GPU timer interval ", index, " out of range (", maxIntervals_, ")");
  const auto [result, values] =
      pool_.getResults<uint64_t>(2 * index, 2, 2 * sizeof(uint64_t), sizeof(uint64_t),
                                 vk::QueryResultFlagBits::e64 | vk::QueryResultFlagBits::eWait);
  if (result != vk::Result::eSuccess) fail("timestamp query ", index, " not available: ", vk::to_string(result));
  const uint64_t ticks = (values[1] - values[0]) & validMask_;
  return static_cast<double>(ticks) * periodNs_ * 1e-6;
}

}  // namespace voltra::gpu
