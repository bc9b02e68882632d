#include "render/transfer_table.hpp"

#include <cstring>

#include "core/error.hpp"
#include "gpu/staging.hpp"

namespace voltra::render {

TransferTable::TransferTable(gpu::Context& context, gpu::CommandSubmitter& submitter, const TransferLut& lut)
    : context_(context),
      submitter_(submitter),
      image_(context, {.type = vk::ImageType::e1D,
                       .format = vk::Format::eR32G32B32A32Sfloat,
                       .extent = {uint32_t(lut.size), 1, 1},
                       .usage = vk::ImageUsageFlagBits::eSampled | vk::ImageUsageFlagBits::eTransferDst,
                       .name = "transfer function table"}) {
  if (!context.supportsLinearFilter(vk::Format::eR32G32B32A32Sfloat)) {
    fail("device '", context.deviceName(), "' cannot filter R32G32B32A32_SFLOAT linearly (transfer function table)");
  }
  update(lut);
}

void TransferTable::update(const TransferLut& lut) {
  if (uint32_t(lut.size) != image_.extent().width) fail("transfer function table size changed");
  const gpu::ImageRegionUpload region{
      .offset = {0, 0, 0},
      .extent = image_.extent(),
      .fill = [&](std::span<std::byte> out) { std::memcpy(out.data(), lut.rgba.data(), out.size()); }};
  const gpu::ImageState before = written_ ? gpu::ImageState{vk::ImageLayout::eShaderReadOnlyOptimal, gpu::access::kComputeRead}
                                          : gpu::ImageState{vk::ImageLayout::eUndefined, gpu::access::kNone};
  gpu::uploadImageRegions(context_, submitter_, image_, before,
                          {vk::ImageLayout::eShaderReadOnlyOptimal, gpu::access::kComputeRead}, std::span(&region, 1));
  written_ = true;
}

}  // namespace voltra::render
