// The raycasting pass: the compute pipeline built for one scene's variant (blend mode,
// shading, gradient source, jitter, skipping, classification order, projection, light,
// early termination as specialization constants), its descriptors and parameter block.
#pragma once

#include <glm/glm.hpp>

#include "gpu/buffer.hpp"
#include "gpu/commands.hpp"
#include "gpu/compute_pipeline.hpp"
#include "gpu/context.hpp"
#include "gpu/image.hpp"
#include "gpu/sampler.hpp"
#include "scene/ray_geometry.hpp"
#include "render/screen_tiles.hpp"
#include "scene/scene.hpp"
#include "shared/raycast_params.h"
#include "volume/bricking.hpp"
#include "volume/transfer_ramps.hpp"

namespace voltra::render {

class DeviceVolume;
class TransferTable;

struct RaycastVariant {
  int mode = shader::kModeComposite;
  bool shading = false;
  int gradientSource = shader::kGradientNone;
  bool jitter = false;
  bool skipping = true;
  int classification = shader::kClassificationPost;
  bool gradientOpacity = false;
  bool perspective = true;
  bool headlight = true;
  bool earlyTermination = true;
  // Exact transfer function: ramp capacities and the step exponent (transfer_ramps.hpp).
  bool exactTransfer = false;
  int alphaRamps = 0;
  int colorRamps = 0;
  int stepExponent = 0;
  int shininessPower = 0;  // shading with an integer shininess in [1, 255]: x^n by squaring
  bool occupancyParts = true;  // the page table's two occupancy parts (bricks up to 64), else one box
  int cornerBits = 0;          // values fetched from a corner atlas of 8- or 16-bit corners; 0: none
  bool wholeVolumeAtlas = false;  // one atlas slot holds the whole volume (BrickLayout::wholeVolume)
  glm::ivec2 tile{8, 8};

  bool operator==(const RaycastVariant&) const = default;
};

// What the scene needs, and nothing more: a MIP scene has no gradient code. `ramps`:
// the exact transfer function (exactTransfer(scene)), or null for the table.
RaycastVariant raycastVariant(const Scene& scene, const TransferRamps* ramps);

struct RaycastInputs {
  const DeviceVolume* volume = nullptr;
  const TransferTable* transfer = nullptr;        // 1D
  const TransferTable* preintegration = nullptr;  // 2D (a placeholder unless pre-integrated)
  const gpu::Sampler* volumeSampler = nullptr;
  const gpu::Sampler* lutSampler = nullptr;      // linear
  const gpu::Image* color = nullptr;
  const gpu::Image* rayInfo = nullptr;
};

class RaycastPass {
 public:
  RaycastPass(gpu::Context& context, const RaycastVariant& variant, const RaycastInputs& inputs);

  const RaycastVariant& variant() const { return variant_; }
  // Points the descriptors at the volume's current atlases and page table (they are new
  // images after the device volume re-packs).
  void bindVolume(const DeviceVolume& volume);
  // The frame's parameters and the tiles it runs (one workgroup each).
  void setFrame(shader::RaycastParams params, const TileSet& tiles);
  // The dispatch; the output images must be in eGeneral.
  void record(const vk::raii::CommandBuffer& cmd) const;
  // LLVM-based drivers compile at the first dispatch: one empty dispatch at load time keeps
  // that out of the first frame.
  void warmUp(gpu::CommandSubmitter& submitter);

 private:
  RaycastVariant variant_;
  RaycastInputs inputs_;
  gpu::ComputePipeline pipeline_;
  gpu::DescriptorSet descriptors_;
  gpu::Buffer params_;
  gpu::Buffer tiles_;
  uint32_t tileCount_ = 0;
};

struct ParamsInputs {
  const Scene* scene = nullptr;
  const RayGeometry* geometry = nullptr;
  const BrickLayout* bricks = nullptr;
  const AtlasLayout* atlas = nullptr;
  WindowMap window;
  glm::dvec2 gradientDecode{1.0, 0.0};
  glm::dvec2 lutCoordinates{1.0, 0.0};             // transfer table
  glm::dvec2 preintegrationCoordinates{1.0, 0.0};  // pre-integration table
  const TransferRamps* ramps = nullptr;            // exact transfer function, if used
};

shader::RaycastParams makeRaycastParams(const ParamsInputs& inputs);

}  // namespace voltra::render
