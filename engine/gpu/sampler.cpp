#include "gpu/sampler.hpp"

#include "gpu/context.hpp"

namespace voltra::gpu {

Sampler::Sampler(Context& context, vk::Filter filter, const char* name) {
  sampler_ = vk::raii::Sampler(context.device(),
                               vk::SamplerCreateInfo{.magFilter = filter,
                                                     .minFilter = filter,
                                                     .mipmapMode = vk::SamplerMipmapMode::eNearest,
                                                     .addressModeU = vk::SamplerAddressMode::eClampToEdge,
                                                     .addressModeV = vk::SamplerAddressMode::eClampToEdge,
                                                     .addressModeW = vk::SamplerAddressMode::eClampToEdge,
                                                     .maxLod = 0.0f});
  context.setName(*sampler_, name);
}

}  // namespace voltra::gpu
