// A VoxelMask on the device (volume/voxel_mask.hpp, built by plan/transition_plan.hpp with
// the transition model) as an R8_UNORM 3D image: the trajectories' neighbourhood to tint
// (trajectories.highlight), which the raycaster samples with the volume's filter and the
// transition's splats fetch per voxel, and the voxels animation.select's sphere or box holds,
// which the raycaster's split tests. One object for the renderer's life, its image replaced
// by a new classification's mask, so the passes that bind it can keep a pointer.
#pragma once

#include <memory>
#include <string>

#include <glm/glm.hpp>

#include "gpu/commands.hpp"
#include "gpu/context.hpp"
#include "gpu/image.hpp"
#include "volume/voxel_mask.hpp"

namespace voltra::render {

class MaskImage {
 public:
  // `key`: the scene key the mask comes from, named by an error (trajectories.highlight,
  // animation.select).
  MaskImage(gpu::Context& context, gpu::CommandSubmitter& submitter, const VoxelMask& mask, std::string key);

  // A new image of `mask`; an empty mask gives one zero texel: nothing is tinted. Passes
  // bound to the old image bind again (RaycastPass::bindResources, SplatPass::setSplats).
  void update(const VoxelMask& mask);

  const gpu::Image& image() const { return *image_; }
  glm::ivec3 origin() const { return origin_; }  // index of the image's first texel
  glm::ivec3 extent() const { return extent_; }

 private:
  gpu::Context& context_;
  gpu::CommandSubmitter& submitter_;
  std::string key_;
  glm::ivec3 origin_{0};
  glm::ivec3 extent_{1};
  std::unique_ptr<gpu::Image> image_;
};

}  // namespace voltra::render
