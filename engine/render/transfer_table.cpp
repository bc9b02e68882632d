#include "render/transfer_table.hpp"

#include <cstring>

#include "core/error.hpp"
#include "gpu/staging.hpp"

namespace voltra::render {

TransferTable::TransferTable(gpu::Context& context, gpu::CommandSubmitter& submitter, vk::ImageType type,
                             uint32_t width, uint32_t height)
    : context_(context),
      submitter_(submitter),
      image_(context, {.type = type,
                       .format = vk::Format::eR32G32B32A32Sfloat,
                       .extent = {width, height, 1},
                       .usage = vk::ImageUsageFlagBits::eSampled | vk::ImageUsageFlagBits::eTransferDst,
                       .name = type == vk::ImageType::e2D ? "pre-integration table" : "transfer function table"}) {
  if (!context.supportsLinearFilter(vk::Format::eR32G32B32A32Sfloat)) {
    fail("device '", context.deviceName(), "' cannot filter R32G32B32A32_SFLOAT linearly (transfer function table)");
  }
}

TransferTable::TransferTable(gpu::Context& context, gpu::CommandSubmitter& submitter, const TransferLut& lut)
    : TransferTable(context, submitter, vk::ImageType::e1D, uint32_t(lut.size), 1) {
  update(lut);
}

TransferTable::TransferTable(gpu::Context& context, gpu::CommandSubmitter& submitter, const PreintegrationTable& table)
    : TransferTable(context, submitter, vk::ImageType::e2D, uint32_t(table.size), uint32_t(table.size)) {
  update(table);
}

std::unique_ptr<TransferTable> TransferTable::placeholder2D(gpu::Context& context, gpu::CommandSubmitter& submitter) {
  std::unique_ptr<TransferTable> table(new TransferTable(context, submitter, vk::ImageType::e2D, 1, 1));
  table->upload(std::vector<float>(4, 0.0f));
  return table;
}

void TransferTable::upload(const std::vector<float>& rgba) {
  const vk::Extent3D extent = image_.extent();
  if (rgba.size() != std::size_t(extent.width) * extent.height * 4) fail("transfer function table size changed");
  const gpu::ImageRegionUpload region{.offset = {0, 0, 0}, .extent = extent, .fill = [&](std::span<std::byte> out) {
                                        std::memcpy(out.data(), rgba.data(), out.size());
                                      }};
  const gpu::ImageState before =
      written_ ? gpu::ImageState{vk::ImageLayout::eShaderReadOnlyOptimal, gpu::access::kComputeRead}
               : gpu::ImageState{vk::ImageLayout::eUndefined, gpu::access::kNone};
  gpu::uploadImageRegions(context_, submitter_, image_, before,
                          {vk::ImageLayout::eShaderReadOnlyOptimal, gpu::access::kComputeRead}, std::span(&region, 1));
  written_ = true;
}

}  // namespace voltra::render
