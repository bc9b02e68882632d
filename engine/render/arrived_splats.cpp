#include "render/arrived_splats.hpp"

#include <cstring>

namespace voltra::render {

ArrivedPlan ArrivedSplats::plan(const shader::GeometryParams& params, uint64_t first, uint64_t count) {
  if (count == 0) return {};
  const uint64_t end = first + count;
  // Every field of the block changes what a splat looks like or where it lands; it is
  // value-initialised before it is filled, so equal frames compare equal byte for byte.
  const bool same = params_ && std::memcmp(&*params_, &params, sizeof params) == 0 && first == first_ && end >= end_;
  ArrivedPlan plan{.use = true, .clear = !same, .first = first, .drawFrom = same ? end_ : first, .end = end};
  params_ = params;
  first_ = first;
  end_ = end;
  return plan;
}

}  // namespace voltra::render
