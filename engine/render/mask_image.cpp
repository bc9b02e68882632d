#include "render/mask_image.hpp"

#include <algorithm>
#include <cstring>
#include <utility>

#include "core/error.hpp"
#include "gpu/staging.hpp"

namespace voltra::render {

MaskImage::MaskImage(gpu::Context& context, gpu::CommandSubmitter& submitter, const VoxelMask& mask, std::string key)
    : context_(context), submitter_(submitter), key_(std::move(key)) {
  update(mask);
}

void MaskImage::update(const VoxelMask& mask) {
  origin_ = mask.empty() ? glm::ivec3(0) : mask.origin;
  extent_ = mask.empty() ? glm::ivec3(1) : mask.extent;
  const uint32_t limit = context_.limits().maxImageDimension3D;
  if (glm::any(glm::greaterThan(glm::uvec3(extent_), glm::uvec3(limit)))) {
    fail(key_, ": the box of its ", extent_.x, "x", extent_.y, "x", extent_.z,
         " voxels exceeds the device's 3D images (", limit, " per side)");
  }
  const vk::Extent3D extent{uint32_t(extent_.x), uint32_t(extent_.y), uint32_t(extent_.z)};
  image_ = std::make_unique<gpu::Image>(
      context_, gpu::ImageDesc{.type = vk::ImageType::e3D,
                               .format = vk::Format::eR8Unorm,
                               .extent = extent,
                               .usage = vk::ImageUsageFlagBits::eSampled | vk::ImageUsageFlagBits::eTransferDst,
                               .name = key_ + " mask"});
  const gpu::ImageRegionUpload region{.offset = {0, 0, 0}, .extent = extent, .fill = [&](std::span<std::byte> out) {
                                        if (mask.empty()) {
                                          std::fill(out.begin(), out.end(), std::byte{0});
                                        } else {
                                          std::memcpy(out.data(), mask.values.data(), out.size());
                                        }
                                      }};
  // Read by the raycaster's compute stage and by the splats' vertex stage.
  const gpu::Access reads{vk::PipelineStageFlagBits2::eComputeShader | vk::PipelineStageFlagBits2::eVertexShader,
                          vk::AccessFlagBits2::eShaderRead};
  gpu::uploadImageRegions(context_, submitter_, *image_, {vk::ImageLayout::eUndefined, gpu::access::kNone},
                          {vk::ImageLayout::eShaderReadOnlyOptimal, reads}, std::span(&region, 1));
}

}  // namespace voltra::render
