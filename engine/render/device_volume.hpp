// The volume on the device: one or two brick atlases sharing one slot assignment (the
// second holds value+gradient beside a pre-classified first), and the page table that
// maps each brick to its slot. Only bricks the plan marks resident are uploaded; a new
// plan (transfer function, window or mode changed) uploads what became visible, reuses
// slots freed by what became empty, and re-packs only when the atlas is full. With a
// whole-volume layout the one slot holds every brick, uploaded once, and a new plan only
// rewrites the page table. Sampled atlases are in SHADER_READ_ONLY_OPTIMAL layout; corner
// atlases are read as storage images, in GENERAL layout; the page table is a storage buffer.
#pragma once

#include <memory>
#include <vector>

#include "gpu/buffer.hpp"
#include "gpu/commands.hpp"
#include "gpu/context.hpp"
#include "gpu/image.hpp"
#include "volume/bricking.hpp"
#include "volume/empty_space.hpp"
#include "volume/volume.hpp"

namespace voltra::render {

vk::Format atlasFormat(AtlasEncoding encoding);

class DeviceVolume {
 public:
  DeviceVolume(gpu::Context& context, gpu::CommandSubmitter& submitter, const Volume& volume, const BrickLayout& layout,
               std::vector<AtlasEncoding> encodings, const BrickPlan& plan, const Preclassification& classification);

  // Applies a new plan. `reclassify`: the pre-classified atlas must be refilled.
  void update(const BrickPlan& plan, const Preclassification& classification, bool reclassify);

  const gpu::Image& atlas(std::size_t i) const { return *atlases_.at(i); }
  std::size_t atlasCount() const { return atlases_.size(); }
  const gpu::Buffer& pageTable() const { return *pageTable_; }
  // 1^3 images for the shader's atlas bindings this volume's atlas does not fill: a
  // sampled float one, and storage images of the two corner formats (in GENERAL layout,
  // like a corner atlas: the shader loads corners as storage images).
  struct Placeholders {
    std::unique_ptr<gpu::Image> sampled;
    std::unique_ptr<gpu::Image> corners8;
    std::unique_ptr<gpu::Image> corners16;
  };
  const Placeholders& placeholders() const { return placeholders_; }
  const BrickLayout& brickLayout() const { return layout_; }
  const AtlasLayout& atlasLayout() const { return atlasLayout_; }
  std::size_t residentCount() const { return residentCount_; }
  vk::DeviceSize deviceBytes() const;

 private:
  void rebuild(const BrickPlan& plan, const Preclassification& classification);
  void createAtlases(std::size_t capacity);
  // Fills the slots of `bricks` (with a whole-volume layout: {0}, the one slot).
  void uploadSlots(const std::vector<std::size_t>& bricks, const Preclassification& classification, bool firstUse,
                   std::size_t onlyAtlas = SIZE_MAX);
  // Resident bricks point at the one slot of a whole-volume layout.
  void assignWholeVolumeSlot(const BrickPlan& plan);
  void uploadPageTable(const BrickPlan& plan);
  void createPlaceholders();

  gpu::Context& context_;
  gpu::CommandSubmitter& submitter_;
  const Volume& volume_;
  BrickLayout layout_;
  std::vector<AtlasEncoding> encodings_;
  AtlasLayout atlasLayout_;
  std::vector<int64_t> slotOfBrick_;  // -1: not resident (in the page table; whole-volume slots hold it anyway)
  std::vector<std::size_t> freeSlots_;
  std::size_t residentCount_ = 0;
  std::vector<std::unique_ptr<gpu::Image>> atlases_;
  std::unique_ptr<gpu::Buffer> pageTable_;
  Placeholders placeholders_;
};

}  // namespace voltra::render
