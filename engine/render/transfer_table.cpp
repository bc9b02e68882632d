#include "render/transfer_table.hpp"

#include <cstring>

#include "core/error.hpp"
#include "gpu/staging.hpp"

namespace voltra::render {

TransferTable::TransferTable(gpu::Context& context, gpu::CommandSubmitter& submitter, uint32_t width, uint32_t height)
    : context_(context),
      submitter_(submitter),
      image_(context, {.type = vk::ImageType::e2D,
                       .format = vk::Format::eR32G32B32A32Sfloat,
                       .extent = {width, height, 1},
                       .usage = vk::ImageUsageFlagBits::eSampled | vk::ImageUsageFlagBits::eTransferDst,
                       .name = height > 1 ? "pre-integration table" : "transfer function table"}) {
  if (!context.supportsLinearFilter(vk::Format::eR32G32B32A32Sfloat)) {
    fail("device '", context.deviceName(), "' cannot filter R32G32B32A32_SFLOAT linearly (transfer function table)");
  }
}

TransferTable::TransferTable(gpu::Context& context, gpu::CommandSubmitter& submitter, const TransferLut& lut)
    : TransferTable(context, submitter, uint32_t(lut.size), 1) {
  update(lut);
}

TransferTable::TransferTable(gpu::Context& context, gpu::CommandSubmitter& submitter, const PreintegrationTable& table)
    : TransferTable(context, submitter, uint32_t(table.size), uint32_t(table.size)) {
  update(table);
}

void TransferTable::upload(const std::vector<float>& rgba) {
  const vk::Extent3D extent = image_.extent();
  if (rgba.size() != std::size_t(extent.width) * extent.height * 4) fail("transfer function table size changed");
  const gpu::ImageRegionUpload region{
      .offset = {0, 0, 0},
      .extent = extent,
      .fill = [&](std::span<std::byte> out) { std::memcpy(out.data(), rgba.data(), out.size()); }};
  const gpu::ImageState before = written_ ? gpu::ImageState{vk::ImageLayout::eShaderReadOnlyOptimal, gpu::access::kComputeRead}
                                          : gpu::ImageState{vk::ImageLayout::eUndefined, gpu::access::kNone};
  gpu::uploadImageRegions(context_, submitter_, image_, before,
                          {vk::ImageLayout::eShaderReadOnlyOptimal, gpu::access::kComputeRead}, std::span(&region, 1));
  written_ = true;
}

}  // namespace voltra::render
