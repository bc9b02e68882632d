#include "gpu/sampler.hpp"

#include "gpu/context.hpp"

namespace voltra::gpu {

Sampler::Sampler(Context& context, vk::Filter filter, const char* name, vk::SamplerAddressMode addressMode) {
  sampler_ = vk::raii::Sampler(context.device(),
                               vk::SamplerCreateInfo{.magFilter = filter,
                                                     .minFilter = filter,
                                                     .mipmapMode = vk::SamplerMipmapMode::eNearest,
                                                     .addressModeU = addressMode,
                                                     .addressModeV = addressMode,
                                                     .addressModeW = addressMode,
                                                     .maxLod = 0.0f,
                                                     .borderColor = vk::BorderColor::eFloatTransparentBlack});
  context.setName(*sampler_, name);
}

}  // namespace voltra::gpu
