#include "render/device_volume.hpp"

#include <algorithm>
#include <bit>
#include <cstring>

#include "core/error.hpp"
#include "core/log.hpp"
#include "gpu/staging.hpp"
#include "shared/raycast_params.h"

namespace voltra::render {

namespace {

// Page table entry x of a resident brick (layout in shaders/shared/raycast_params.h).
uint32_t residentPageEntry(glm::ivec3 slotCoord) {
  const glm::uvec3 c(slotCoord);
  return shader::kPageResident | c.x | (c.y << 10) | (c.z << 20);
}

}  // namespace

vk::Format atlasFormat(AtlasEncoding encoding) {
  switch (encoding) {
    case AtlasEncoding::kValue8: return vk::Format::eR8Unorm;
    case AtlasEncoding::kValue16: return vk::Format::eR16Unorm;
    case AtlasEncoding::kValueFloat: return vk::Format::eR32Sfloat;
    case AtlasEncoding::kValueGradient16:
    case AtlasEncoding::kClassified16: return vk::Format::eR16G16B16A16Unorm;
    case AtlasEncoding::kValueGradientFloat: return vk::Format::eR32G32B32A32Sfloat;
    case AtlasEncoding::kCorners8: return vk::Format::eR16G16B16A16Uint;
    case AtlasEncoding::kCorners16: return vk::Format::eR32G32B32A32Uint;
  }
  return vk::Format::eUndefined;
}

DeviceVolume::DeviceVolume(gpu::Context& context, gpu::CommandSubmitter& submitter, const Volume& volume,
                           const BrickLayout& layout, std::vector<AtlasEncoding> encodings, const BrickPlan& plan,
                           const Preclassification& classification)
    : context_(context), submitter_(submitter), volume_(volume), layout_(layout), encodings_(std::move(encodings)) {
  for (AtlasEncoding encoding : encodings_) {
    // A corner atlas is loaded as a storage image, never filtered.
    if (!isCornerAtlas(encoding) && !context.supportsLinearFilter(atlasFormat(encoding))) {
      fail("device '", context.deviceName(), "' cannot filter ", vk::to_string(atlasFormat(encoding)),
           " linearly, which the brick atlas needs");
    }
  }
  rebuild(plan, classification);
  createPlaceholders();
}

namespace {

// A corner atlas is read as a storage image (GENERAL layout), the others are sampled.
gpu::ImageState readState(AtlasEncoding encoding) {
  return {isCornerAtlas(encoding) ? vk::ImageLayout::eGeneral : vk::ImageLayout::eShaderReadOnlyOptimal,
          gpu::access::kComputeRead};
}

}  // namespace

void DeviceVolume::createPlaceholders() {
  auto make = [&](vk::Format format, std::size_t bytes, bool storage, const char* name) {
    auto image = std::make_unique<gpu::Image>(
        context_,
        gpu::ImageDesc{.type = vk::ImageType::e3D,
                       .format = format,
                       .extent = {1, 1, 1},
                       .usage = (storage ? vk::ImageUsageFlagBits::eStorage : vk::ImageUsageFlagBits::eSampled) |
                                vk::ImageUsageFlagBits::eTransferDst,
                       .name = name});
    const gpu::ImageRegionUpload region{
        .offset = {0, 0, 0}, .extent = {1, 1, 1}, .fill = [bytes](std::span<std::byte> out) {
          std::fill_n(out.data(), bytes, std::byte{0});
        }};
    gpu::uploadImageRegions(
        context_, submitter_, *image, {vk::ImageLayout::eUndefined, gpu::access::kNone},
        {storage ? vk::ImageLayout::eGeneral : vk::ImageLayout::eShaderReadOnlyOptimal, gpu::access::kComputeRead},
        std::span(&region, 1));
    return image;
  };
  placeholders_.sampled = make(vk::Format::eR8Unorm, 1, false, "sampled atlas placeholder");
  placeholders_.corners8 = make(atlasFormat(AtlasEncoding::kCorners8), 8, true, "8-bit corner atlas placeholder");
  placeholders_.corners16 = make(atlasFormat(AtlasEncoding::kCorners16), 16, true, "16-bit corner atlas placeholder");
}

void DeviceVolume::rebuild(const BrickPlan& plan, const Preclassification& classification) {
  slotOfBrick_.assign(layout_.brickCount(), -1);
  freeSlots_.clear();
  residentCount_ = plan.residentCount;
  if (layout_.wholeVolume) {
    // One slot, filled once: a new plan only rewrites the page table.
    createAtlases(1);
    assignWholeVolumeSlot(plan);
    uploadSlots({0}, classification, true);
    uploadPageTable(plan);
    return;
  }
  createAtlases(plan.residentCount);
  std::vector<std::size_t> bricks;
  for (std::size_t b = 0; b < plan.resident.size(); ++b) {
    if (!plan.resident[b]) continue;
    slotOfBrick_[b] = int64_t(bricks.size());
    bricks.push_back(b);
  }
  for (std::size_t s = atlasLayout_.capacity(); s-- > bricks.size();) freeSlots_.push_back(s);
  uploadSlots(bricks, classification, true);
  uploadPageTable(plan);
}

void DeviceVolume::assignWholeVolumeSlot(const BrickPlan& plan) {
  for (std::size_t b = 0; b < plan.resident.size(); ++b) slotOfBrick_[b] = plan.resident[b] ? 0 : -1;
}

void DeviceVolume::createAtlases(std::size_t capacity) {
  atlasLayout_ = makeAtlasLayout(capacity, layout_.slotExtent(), int(context_.limits().maxImageDimension3D));
  atlases_.clear();
  const glm::ivec3 extent = atlasLayout_.extent();
  for (std::size_t i = 0; i < encodings_.size(); ++i) {
    atlases_.push_back(std::make_unique<gpu::Image>(
        context_, gpu::ImageDesc{.type = vk::ImageType::e3D,
                                 .format = atlasFormat(encodings_[i]),
                                 .extent = {uint32_t(extent.x), uint32_t(extent.y), uint32_t(extent.z)},
                                 .usage = (isCornerAtlas(encodings_[i]) ? vk::ImageUsageFlagBits::eStorage
                                                                        : vk::ImageUsageFlagBits::eSampled) |
                                          vk::ImageUsageFlagBits::eTransferDst,
                                 .name = "brick atlas " + std::to_string(i)}));
  }
}

void DeviceVolume::uploadSlots(const std::vector<std::size_t>& bricks, const Preclassification& classification,
                               bool firstUse, std::size_t onlyAtlas) {
  const glm::ivec3 slot = layout_.slotExtent();
  for (std::size_t a = 0; a < atlases_.size(); ++a) {
    if (onlyAtlas != SIZE_MAX && a != onlyAtlas) continue;
    const AtlasEncoding encoding = encodings_[a];
    // Large slots go up in slabs of about kSlabBytes: a region is filled by one thread and
    // must fit the reused staging buffer (a 130^3 RGBA16 slot is 17 MiB).
    constexpr std::size_t kSlabBytes = 1 << 20;
    const std::size_t layerBytes = std::size_t(slot.x) * slot.y * texelBytes(encoding);
    const int layersPerSlab = int(std::clamp<std::size_t>(kSlabBytes / layerBytes, 1, std::size_t(slot.z)));
    std::vector<gpu::ImageRegionUpload> regions;
    regions.reserve(bricks.size() * std::size_t((slot.z + layersPerSlab - 1) / layersPerSlab));
    for (std::size_t brick : bricks) {
      const std::size_t slotIndex = layout_.wholeVolume ? 0 : std::size_t(slotOfBrick_[brick]);
      const glm::ivec3 origin = atlasLayout_.slotCoord(slotIndex) * slot;
      for (int begin = 0; begin < slot.z; begin += layersPerSlab) {
        const SlotLayers layers{begin, std::min(begin + layersPerSlab, slot.z)};
        regions.push_back({.offset = {origin.x, origin.y, origin.z + layers.begin},
                           .extent = {uint32_t(slot.x), uint32_t(slot.y), uint32_t(layers.end - layers.begin)},
                           .fill = [this, brick, encoding, layers, &classification](std::span<std::byte> out) {
                             fillSlotLayers(volume_, layout_, layout_.brickCoord(brick), encoding, layers, out,
                                            classification);
                           }});
      }
    }
    // An atlas nobody wrote yet starts undefined; later uploads keep what is there.
    const gpu::ImageState before =
        firstUse ? gpu::ImageState{vk::ImageLayout::eUndefined, gpu::access::kNone} : readState(encoding);
    gpu::uploadImageRegions(context_, submitter_, *atlases_[a], before, readState(encoding), regions);
  }
}

void DeviceVolume::uploadPageTable(const BrickPlan& plan) {
  if (!pageTable_) {
    pageTable_ =
        std::make_unique<gpu::Buffer>(context_, vk::DeviceSize(layout_.brickCount()) * 4 * sizeof(uint32_t),
                                      vk::BufferUsageFlagBits::eStorageBuffer | vk::BufferUsageFlagBits::eTransferDst,
                                      gpu::MemoryUsage::kDeviceLocal, "page table");
  }
  std::vector<uint32_t> texels(layout_.brickCount() * 4, 0);
  // MIP and MinIP read the brick's value bounds, isosurface its side of the iso value, and
  // composite its occupancy parts (or, for large bricks, their bounding box).
  const bool extremes = plan.rule == SkipRule::kTransparentBelowMax || plan.rule == SkipRule::kTransparentAboveMin;
  const bool iso = plan.rule == SkipRule::kIsoRange;
  const bool parts = pageTableHoldsParts(layout_.brickSize);
  for (std::size_t b = 0; b < layout_.brickCount(); ++b) {
    uint32_t* texel = &texels[4 * b];
    texel[0] = slotOfBrick_[b] >= 0 ? residentPageEntry(atlasLayout_.slotCoord(std::size_t(slotOfBrick_[b])))
                                    : shader::kPageNotResident;
    if (extremes) {
      texel[1] = std::bit_cast<uint32_t>(plan.valueMax[b]);
      texel[2] = std::bit_cast<uint32_t>(plan.valueMin[b]);
    } else if (iso) {
      texel[3] = plan.aboveIso[b];
    } else if (parts) {
      const std::array<uint32_t, 3> words = packOccupancyParts(plan.occupancyParts[b]);
      std::copy(words.begin(), words.end(), texel + 1);
    } else {
      const HalfVoxelBox box = boundingBox(plan.occupancyParts[b]);
      texel[1] = packHalfVoxels(box.lo);
      texel[2] = packHalfVoxels(box.hi);
    }
  }
  gpu::uploadBuffer(context_, submitter_, *pageTable_, std::as_bytes(std::span(texels)), gpu::access::kComputeRead);
}

void DeviceVolume::update(const BrickPlan& plan, const Preclassification& classification, bool reclassify) {
  if (layout_.wholeVolume) {
    residentCount_ = plan.residentCount;
    assignWholeVolumeSlot(plan);
    // Pre-classified voxels change with the transfer function; the others stay.
    if (reclassify) uploadSlots({0}, classification, false, 0);
    uploadPageTable(plan);
    return;
  }
  std::vector<std::size_t> added;
  for (std::size_t b = 0; b < plan.resident.size(); ++b) {
    if (!plan.resident[b] && slotOfBrick_[b] >= 0) {
      freeSlots_.push_back(std::size_t(slotOfBrick_[b]));
      slotOfBrick_[b] = -1;
    } else if (plan.resident[b] && slotOfBrick_[b] < 0) {
      added.push_back(b);
    }
  }
  if (added.size() > freeSlots_.size()) {
    // The atlas is full: re-pack every resident brick into a new one.
    log::info("brick atlas full, re-packing ", plan.residentCount, " bricks");
    rebuild(plan, classification);
    return;
  }
  std::sort(freeSlots_.begin(), freeSlots_.end(), std::greater<>());  // lowest slot last, taken first
  for (std::size_t b : added) {
    slotOfBrick_[b] = int64_t(freeSlots_.back());
    freeSlots_.pop_back();
  }
  residentCount_ = plan.residentCount;
  if (reclassify) {
    // Pre-classified bricks change with the transfer function: refill every resident one.
    std::vector<std::size_t> resident;
    for (std::size_t b = 0; b < slotOfBrick_.size(); ++b) {
      if (slotOfBrick_[b] >= 0) resident.push_back(b);
    }
    uploadSlots(resident, classification, false, 0);
    if (!added.empty() && atlases_.size() > 1) uploadSlots(added, classification, false, 1);
  } else if (!added.empty()) {
    uploadSlots(added, classification, false);
  }
  uploadPageTable(plan);
}

vk::DeviceSize DeviceVolume::deviceBytes() const {
  vk::DeviceSize bytes = pageTable_ ? pageTable_->size() : 0;
  for (const auto& atlas : atlases_) bytes += atlas->memorySize();
  return bytes;
}

}  // namespace voltra::render
