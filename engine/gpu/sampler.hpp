// Samplers voltra uses: clamp-to-edge (the volume's border value continues outward,
// matching the CPU reference), unnormalized-free, no mipmaps.
#pragma once

#include "gpu/vk.hpp"

namespace voltra::gpu {

class Context;

class Sampler {
 public:
  Sampler(Context& context, vk::Filter filter, const char* name,
          vk::SamplerAddressMode addressMode = vk::SamplerAddressMode::eClampToEdge);
  vk::Sampler handle() const { return *sampler_; }

 private:
  vk::raii::Sampler sampler_{nullptr};
};

}  // namespace voltra::gpu
