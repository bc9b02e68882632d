// What the raycaster reads, on the device, for one scene: the bricked volume (atlases and
// page table), the transfer and pre-integration tables, and the samplers, made as the
// scene plan says. A new classification updates them in place (change paths of Renderer).
#pragma once

#include <memory>

#include "gpu/commands.hpp"
#include "gpu/context.hpp"
#include "gpu/sampler.hpp"
#include "plan/classification_tables.hpp"
#include "plan/scene_plan.hpp"
#include "render/device_volume.hpp"
#include "render/transfer_table.hpp"
#include "volume/empty_space.hpp"
#include "volume/volume.hpp"

namespace voltra::render {

class SceneResources {
 public:
  // `volume` must outlive the resources; `occupancy` is the empty-space plan of the
  // plan's brick layout for `tables`.
  SceneResources(gpu::Context& context, gpu::CommandSubmitter& submitter, const Volume& volume, const ScenePlan& plan,
                 const ClassificationTables& tables, const Interpolation interpolation, const BrickPlan& occupancy);

  // New tables and their occupancy. `refillClassified`: the pre-classified atlas holds
  // colours of the old tables and is filled again. A table of another size is a new image
  // (passes bind it again: RaycastPass::bindResources).
  void update(const ClassificationTables& tables, const BrickPlan& occupancy, bool refillClassified);

  const DeviceVolume& volume() const { return *volume_; }
  const TransferTable& transfer() const { return *transfer_; }
  const TransferTable& preintegration() const { return *preintegration_; }
  const gpu::Sampler& volumeSampler() const { return volumeSampler_; }
  const gpu::Sampler& tableSampler() const { return tableSampler_; }

 private:
  gpu::Context& context_;
  gpu::CommandSubmitter& submitter_;
  gpu::Sampler volumeSampler_;
  gpu::Sampler tableSampler_;  // linear
  std::unique_ptr<DeviceVolume> volume_;
  std::unique_ptr<TransferTable> transfer_;
  std::unique_ptr<TransferTable> preintegration_;  // a placeholder unless pre-integrated
};

}  // namespace voltra::render
