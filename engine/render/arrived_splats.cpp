#include "render/arrived_splats.hpp"

#include <cstring>

namespace voltra::render {

ArrivedPlan ArrivedSplats::plan(const shader::GeometryParams& params, uint64_t arrived) {
  if (arrived == 0) return {};
  // Every field of the block changes what a splat looks like or where it lands; it is
  // value-initialised before it is filled, so equal frames compare equal byte for byte.
  const bool same = params_ && std::memcmp(&*params_, &params, sizeof params) == 0 && arrived >= arrived_;
  ArrivedPlan plan{.use = true, .clear = !same, .drawFrom = same ? arrived_ : 0, .arrived = arrived};
  params_ = params;
  arrived_ = arrived;
  return plan;
}

}  // namespace voltra::render
