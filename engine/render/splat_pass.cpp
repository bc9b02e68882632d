#include "render/splat_pass.hpp"

#include <cmath>

#include "gpu/rendering.hpp"
#include "gpu/staging.hpp"
#include "render/splat_order.hpp"
#include "shaders/splat_layer_frag.spv.h"
#include "shaders/splat_oit_frag.spv.h"
#include "shaders/splat_over_frag.spv.h"
#include "shaders/splat_vert.spv.h"

namespace voltra::render {
namespace {

static_assert(sizeof(shader::SplatRecord) == 20, "the vertex layout below");

std::span<const uint32_t> fragmentStage(GeometryOutput output) {
  switch (output) {
    case GeometryOutput::kLayer: return kSplatLayerFragSpirv;
    case GeometryOutput::kOit: return kSplatOitFragSpirv;
    case GeometryOutput::kOver: return kSplatOverFragSpirv;
  }
  return kSplatLayerFragSpirv;
}

gpu::ShaderInterfaceDesc splatInterface(const GeometryTarget& target) {
  using vk::DescriptorType;
  using Stage = vk::ShaderStageFlagBits;
  gpu::ShaderInterfaceDesc desc{
      .name = "splats",
      .bindings = {
          {shader::kGeometryBindingParams, DescriptorType::eUniformBuffer, 1, Stage::eVertex | Stage::eFragment},
          {shader::kGeometryBindingTransfer, DescriptorType::eCombinedImageSampler, 1, Stage::eVertex}}};
  if (target.output == GeometryOutput::kOver) {
    desc.bindings.push_back({shader::kGeometryBindingRayInfo, DescriptorType::eStorageImage, 1, Stage::eFragment});
  }
  return desc;
}

int shininessPower(const Scene& scene) {
  const double n = scene.shading.shininess;
  return scene.shading.enabled && n >= 1.0 && n <= 255.0 && n == std::floor(n) ? int(n) : 0;
}

gpu::GraphicsPipelineDesc splatPipeline(const Scene& scene, const GeometryTarget& target) {
  gpu::GraphicsPipelineDesc desc{
      .name = "splats",
      .vertexSpirv = kSplatVertSpirv,
      .fragmentSpirv = fragmentStage(target.output),
      .topology = gpu::Topology::kPoints,
      .vertexBindings = {{.binding = 0,
                          .stride = sizeof(shader::SplatRecord),
                          .inputRate = vk::VertexInputRate::eVertex}},
      .vertexAttributes = {{.location = 0, .binding = 0, .format = vk::Format::eR32Uint, .offset = 0},
                           {.location = 1, .binding = 0, .format = vk::Format::eR32Sfloat, .offset = 4},
                           {.location = 2, .binding = 0, .format = vk::Format::eR32G32B32Sfloat, .offset = 8}},
      .colorAttachments = target.attachments()};
  desc.vertexConstants.setBool(shader::kGeometrySpecShading, scene.shading.enabled);
  desc.vertexConstants.setBool(shader::kGeometrySpecHeadlight, scene.light.type == LightType::kHeadlight);
  desc.vertexConstants.setBool(shader::kGeometrySpecPerspective, scene.camera.projection == Projection::kPerspective);
  desc.vertexConstants.setInt(shader::kGeometrySpecShininessPower, shininessPower(scene));
  desc.fragmentConstants.setInt(shader::kSplatSpecKernel, scene.splats.kernel == SplatKernel::kGaussian
                                                              ? shader::kSplatKernelGaussian
                                                              : shader::kSplatKernelFlat);
  return desc;
}

// The raycaster's depth metric of each splat's centre, in double (the order is the host's).
std::vector<float> splatDepths(const std::vector<shader::SplatRecord>& splats, const shader::GeometryParams& p,
                               bool perspective) {
  std::vector<float> depths(splats.size());
  const glm::dvec3 eye(p.eye), forward(p.forward), origin(p.volumeOrigin);
  const glm::dmat3 a(glm::dvec3(p.indexToWorld[0]), glm::dvec3(p.indexToWorld[1]), glm::dvec3(p.indexToWorld[2]));
  const glm::ivec3 dims = p.volumeDims;
  for (std::size_t i = 0; i < splats.size(); ++i) {
    const uint32_t v = splats[i].voxel;
    const glm::dvec3 index(v % uint32_t(dims.x), (v / uint32_t(dims.x)) % uint32_t(dims.y),
                           v / uint32_t(dims.x * dims.y));
    const glm::dvec3 d = origin + a * (index + 0.5) - eye;
    depths[i] = float(perspective ? glm::length(d) : glm::dot(d, forward));
  }
  return depths;
}

}  // namespace

SplatPass::SplatPass(gpu::Context& context, gpu::CommandSubmitter& submitter, const Scene& scene,
                     const TransferTable& table, const gpu::Sampler& tableSampler, const GeometryTarget& target)
    : context_(context),
      submitter_(submitter),
      target_(target),
      sorted_(scene.splats.blend == SplatBlend::kSorted),
      perspective_(scene.camera.projection == Projection::kPerspective),
      interface_(context, splatInterface(target)),
      pipeline_(context, interface_, splatPipeline(scene, target)),
      descriptors_(context, interface_),
      params_(context, sizeof(shader::GeometryParams), vk::BufferUsageFlagBits::eUniformBuffer,
              gpu::MemoryUsage::kUpload, "splat parameters") {
  descriptors_.bindUniformBuffer(shader::kGeometryBindingParams, params_.handle());
  descriptors_.bindSampledImage(shader::kGeometryBindingTransfer, table.image().view(), tableSampler.handle());
  if (target_.output == GeometryOutput::kOver) {
    descriptors_.bindStorageImage(shader::kGeometryBindingRayInfo, target_.frame->rayInfo().view());
  }
}

void SplatPass::setSplats(const SplatSet& splats) {
  splats_ = splats.splats;
  const vk::DeviceSize bytes = std::max<vk::DeviceSize>(splats_.size() * sizeof(shader::SplatRecord), 4);
  vertices_ = std::make_unique<gpu::Buffer>(
      context_, bytes, vk::BufferUsageFlagBits::eVertexBuffer | vk::BufferUsageFlagBits::eTransferDst,
      gpu::MemoryUsage::kDeviceLocal, "splat records");
  if (!splats_.empty()) {
    gpu::uploadBuffer(context_, submitter_, *vertices_, std::as_bytes(std::span(splats_)),
                      {vk::PipelineStageFlagBits2::eVertexAttributeInput, vk::AccessFlagBits2::eVertexAttributeRead});
  }
  if (sorted_) {
    order_ =
        std::make_unique<gpu::Buffer>(context_, std::max<vk::DeviceSize>(splats_.size() * sizeof(uint32_t), 4),
                                      vk::BufferUsageFlagBits::eIndexBuffer, gpu::MemoryUsage::kUpload, "splat order");
  }
}

void SplatPass::setFrame(const shader::GeometryParams& params) {
  params_.write(std::span<const shader::GeometryParams>(&params, 1));
  if (sorted_ && !splats_.empty()) {
    const std::vector<uint32_t> order = backToFrontOrder(splatDepths(splats_, params, perspective_));
    order_->write(std::span<const uint32_t>(order));
  }
}

void SplatPass::record(const vk::raii::CommandBuffer& cmd) const {
  const std::vector<gpu::RenderTarget> targets = target_.renderTargets();
  const gpu::RenderingScope rendering(cmd, target_.extent(), targets);
  const vk::Buffer vertices = vertices_->handle();
  gpu::draw(cmd, pipeline_, descriptors_.handle(),
            {.extent = target_.extent(),
             .vertexBuffers = std::span(&vertices, 1),
             .indexBuffer = sorted_ ? order_->handle() : vk::Buffer(nullptr),
             .count = uint32_t(splats_.size())});
}

}  // namespace voltra::render
