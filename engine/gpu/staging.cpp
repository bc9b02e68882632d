#include "gpu/staging.hpp"

#include <algorithm>
#include <optional>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/stopwatch.hpp"
#include "gpu/buffer.hpp"
#include "gpu/context.hpp"
#include "gpu/image.hpp"

namespace voltra::gpu {
namespace {

vk::DeviceSize regionBytes(const ImageRegionUpload& region, uint32_t texel) {
  return vk::DeviceSize(region.extent.width) * region.extent.height * region.extent.depth * texel;
}

vk::DeviceSize alignUp(vk::DeviceSize value, vk::DeviceSize alignment) {
  return (value + alignment - 1) / alignment * alignment;
}

}  // namespace

void uploadImageRegions(Context& context, CommandSubmitter& submitter, const Image& image, ImageState before,
                        ImageState after, std::span<const ImageRegionUpload> regions, vk::DeviceSize stagingBytes) {
  const uint32_t texel = texelSize(image.format());
  vk::DeviceSize largest = 0;
  vk::DeviceSize total = 0;
  for (const auto& region : regions) {
    largest = std::max(largest, regionBytes(region, texel));
    total += alignUp(regionBytes(region, texel), 16);
  }
  // Small uploads get a buffer of their size; large ones reuse one buffer per batch.
  const vk::DeviceSize capacity = std::max(std::min(stagingBytes, total), alignUp(largest, 16));
  std::optional<Buffer> staging;

  std::size_t next = 0;
  bool first = true;
  do {
    // Take as many regions as fit in one staging buffer.
    std::vector<vk::DeviceSize> offsets;
    vk::DeviceSize used = 0;
    std::size_t end = next;
    while (end < regions.size() && used + regionBytes(regions[end], texel) <= capacity) {
      offsets.push_back(used);
      used = alignUp(used + regionBytes(regions[end], texel), 16);
      ++end;
    }
    if (!staging && used > 0) {
      staging.emplace(context, capacity, vk::BufferUsageFlagBits::eTransferSrc, MemoryUsage::kUpload,
                      image.name() + " staging");
    }
    Stopwatch fillTime;
    std::byte* base = staging ? staging->mapped().data() : nullptr;
    const auto count = static_cast<std::ptrdiff_t>(end - next);
#pragma omp parallel for schedule(dynamic, 4)
    for (std::ptrdiff_t i = 0; i < count; ++i) {
      const auto& region = regions[next + i];
      region.fill({base + offsets[i], static_cast<std::size_t>(regionBytes(region, texel))});
    }
    const bool last = end == regions.size();
    const double fillMs = fillTime.elapsedMs();
    Stopwatch copyTime;
    submitter.submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
      if (first) {
        imageBarrier(cmd, image.handle(), before.layout, vk::ImageLayout::eTransferDstOptimal, before.access,
                     access::kTransferWrite);
      } else {
        imageBarrier(cmd, image.handle(), vk::ImageLayout::eTransferDstOptimal, vk::ImageLayout::eTransferDstOptimal,
                     access::kTransferWrite, access::kTransferWrite);
      }
      std::vector<vk::BufferImageCopy> copies;
      copies.reserve(offsets.size());
      for (std::size_t i = 0; i < offsets.size(); ++i) {
        const auto& region = regions[next + i];
        copies.push_back({.bufferOffset = offsets[i],
                          .imageSubresource = {.aspectMask = vk::ImageAspectFlagBits::eColor, .layerCount = 1},
                          .imageOffset = region.offset,
                          .imageExtent = region.extent});
      }
      if (!copies.empty()) {
        cmd.copyBufferToImage(staging->handle(), image.handle(), vk::ImageLayout::eTransferDstOptimal, copies);
      }
      if (last) {
        imageBarrier(cmd, image.handle(), vk::ImageLayout::eTransferDstOptimal, after.layout, access::kTransferWrite,
                     after.access);
      }
    });
    log::debug(image.name(), ": ", end - next, " regions, ", used >> 20, " MiB: fill ", fillMs, " ms, copy ",
               copyTime.elapsedMs(), " ms");
    first = false;
    next = end;
  } while (next < regions.size());
}

void uploadBuffer(Context& context, CommandSubmitter& submitter, const Buffer& buffer, std::span<const std::byte> data,
                  Access after) {
  if (data.size() > buffer.size())
    fail("upload of ", data.size(), " bytes into buffer '", buffer.name(), "' of ", buffer.size());
  if (data.empty()) return;
  Buffer staging(context, data.size(), vk::BufferUsageFlagBits::eTransferSrc, MemoryUsage::kUpload,
                 buffer.name() + " staging");
  std::memcpy(staging.mapped().data(), data.data(), data.size());
  submitter.submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
    cmd.copyBuffer(staging.handle(), buffer.handle(), vk::BufferCopy{.size = data.size()});
    bufferBarrier(cmd, buffer.handle(), access::kTransferWrite, after);
  });
}

std::vector<std::byte> readBuffer(Context& context, CommandSubmitter& submitter, const Buffer& buffer, Access before) {
  Buffer readback(context, buffer.size(), vk::BufferUsageFlagBits::eTransferDst, MemoryUsage::kReadback,
                  buffer.name() + " readback");
  submitter.submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
    bufferBarrier(cmd, buffer.handle(), before, access::kTransferRead);
    cmd.copyBuffer(buffer.handle(), readback.handle(), vk::BufferCopy{.size = buffer.size()});
    bufferBarrier(cmd, readback.handle(), access::kTransferWrite, access::kHostRead);
  });
  auto mapped = readback.mapped();
  return {mapped.begin(), mapped.end()};
}

std::vector<std::byte> readImage(Context& context, CommandSubmitter& submitter, const Image& image, ImageState before) {
  const auto extent = image.extent();
  const vk::DeviceSize bytes = vk::DeviceSize(extent.width) * extent.height * extent.depth * texelSize(image.format());
  Buffer readback(context, bytes, vk::BufferUsageFlagBits::eTransferDst, MemoryUsage::kReadback,
                  image.name() + " readback");
  submitter.submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
    imageBarrier(cmd, image.handle(), before.layout, vk::ImageLayout::eTransferSrcOptimal, before.access,
                 access::kTransferRead);
    cmd.copyImageToBuffer(
        image.handle(), vk::ImageLayout::eTransferSrcOptimal, readback.handle(),
        vk::BufferImageCopy{.imageSubresource = {.aspectMask = vk::ImageAspectFlagBits::eColor, .layerCount = 1},
                            .imageExtent = extent});
    bufferBarrier(cmd, readback.handle(), access::kTransferWrite, access::kHostRead);
  });
  auto mapped = readback.mapped();
  return {mapped.begin(), mapped.end()};
}

}  // namespace voltra::gpu
