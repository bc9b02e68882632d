// Staging transfers: host data into device-local buffers and image regions, device
// images back to the host. Uploads go in batches through one host-visible buffer, and
// each region's bytes are written straight into staging memory by a fill callback, so a
// large volume is never held twice on the host.
#pragma once

#include <functional>
#include <span>
#include <vector>

#include "gpu/commands.hpp"
#include "gpu/vk.hpp"

namespace voltra::gpu {

class Buffer;
class Context;
class Image;

struct ImageRegionUpload {
  vk::Offset3D offset;
  vk::Extent3D extent;
  // Writes extent.width*height*depth texels, x fastest, tightly packed.
  std::function<void(std::span<std::byte>)> fill;
};

struct ImageState {
  vk::ImageLayout layout;
  Access access;
};

// Uploads `regions` into `image`, moving it from `before` to `after`. Regions are filled
// in parallel on the host, in batches through one staging buffer of `stagingBytes`. A
// small buffer, reused, stays in cache and is faulted in once: on lavapipe the 148 MiB
// shaded bench atlas went up in 160-200 ms through 8 MiB and in 420-520 ms through 64 MiB,
// most of it first touches of fresh staging pages and copies from memory.
void uploadImageRegions(Context& context, CommandSubmitter& submitter, const Image& image, ImageState before,
                        ImageState after, std::span<const ImageRegionUpload> regions,
                        vk::DeviceSize stagingBytes = 8ull << 20);

void uploadBuffer(Context& context, CommandSubmitter& submitter, const Buffer& buffer, std::span<const std::byte> data,
                  Access after);

// Copies a whole buffer back (it needs eTransferSrc); `before` says how it was last written.
std::vector<std::byte> readBuffer(Context& context, CommandSubmitter& submitter, const Buffer& buffer, Access before);

// Copies a whole image back; `before` says how the image was last used, and the image is
// left in eTransferSrcOptimal.
std::vector<std::byte> readImage(Context& context, CommandSubmitter& submitter, const Image& image, ImageState before);

}  // namespace voltra::gpu
