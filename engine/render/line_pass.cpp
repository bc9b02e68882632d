#include "render/line_pass.hpp"

#include <cmath>

#include "core/error.hpp"
#include "gpu/rendering.hpp"
#include "gpu/staging.hpp"
#include "plan/line_colors.hpp"
#include "render/trajectory_lines.hpp"
#include "shaders/line_layer_frag.spv.h"
#include "shaders/line_oit_frag.spv.h"
#include "shaders/line_over_frag.spv.h"
#include "shaders/line_vert.spv.h"

namespace voltra::render {
namespace {

static_assert(sizeof(LineVertex) == 40, "the vertex layout below");

std::span<const uint32_t> fragmentStage(GeometryOutput output) {
  switch (output) {
    case GeometryOutput::kLayer: return kLineLayerFragSpirv;
    case GeometryOutput::kOit: return kLineOitFragSpirv;
    case GeometryOutput::kOver: return kLineOverFragSpirv;
  }
  return kLineLayerFragSpirv;
}

gpu::LineRasterization lineRasterization(LineMode mode) {
  switch (mode) {
    case LineMode::kDefault: return gpu::LineRasterization::kDefault;
    case LineMode::kRectangular: return gpu::LineRasterization::kRectangular;
    case LineMode::kBresenham: return gpu::LineRasterization::kBresenham;
    case LineMode::kSmooth: return gpu::LineRasterization::kSmooth;
  }
  return gpu::LineRasterization::kDefault;
}

gpu::ShaderInterfaceDesc lineInterface(const GeometryTarget& target) {
  using vk::DescriptorType;
  using Stage = vk::ShaderStageFlagBits;
  gpu::ShaderInterfaceDesc desc{.name = "lines",
                                .bindings = {{shader::kGeometryBindingParams, DescriptorType::eUniformBuffer, 1,
                                              Stage::eVertex | Stage::eFragment}}};
  if (target.output == GeometryOutput::kOver) {
    desc.bindings.push_back({shader::kGeometryBindingRayInfo, DescriptorType::eStorageImage, 1, Stage::eFragment});
  }
  return desc;
}

gpu::GraphicsPipelineDesc linePipeline(const Scene& scene, const GeometryTarget& target) {
  const bool perspective = scene.camera.projection == Projection::kPerspective;
  gpu::GraphicsPipelineDesc desc{
      .name = "lines",
      .vertexSpirv = kLineVertSpirv,
      .fragmentSpirv = fragmentStage(target.output),
      .topology = gpu::Topology::kLines,
      .vertexBindings = {{.binding = 0, .stride = sizeof(LineVertex), .inputRate = vk::VertexInputRate::eVertex}},
      .vertexAttributes = {{.location = 0, .binding = 0, .format = vk::Format::eR32G32B32Sfloat, .offset = 0},
                           {.location = 1, .binding = 0, .format = vk::Format::eR32G32B32Sfloat, .offset = 12},
                           {.location = 2, .binding = 0, .format = vk::Format::eR32G32B32A32Sfloat, .offset = 24}},
      .colorAttachments = target.attachments(),
      .lineRasterization = lineRasterization(scene.lines.rasterization),
      .wideLines = scene.lines.width != 1.0};
  desc.vertexConstants.setBool(shader::kGeometrySpecPerspective, perspective);
  const double n = scene.shading.shininess;
  desc.fragmentConstants.setBool(shader::kGeometrySpecLit, scene.lines.lit);
  desc.fragmentConstants.setBool(shader::kGeometrySpecHeadlight, scene.light.type == LightType::kHeadlight);
  desc.fragmentConstants.setBool(shader::kGeometrySpecPerspective, perspective);
  desc.fragmentConstants.setInt(shader::kGeometrySpecShininessPower,
                                n >= 1.0 && n <= 255.0 && n == std::floor(n) ? int(n) : 0);
  return desc;
}

}  // namespace

std::vector<LineVertex> lineVertices(const Scene& scene, const Volume& volume) {
  const std::vector<std::vector<glm::dvec4>> colors = linePointColors(scene, volume);
  std::vector<LineVertex> vertices;
  for (std::size_t l = 0; l < scene.lines.polylines.size(); ++l) {
    const std::vector<glm::dvec3>& points = scene.lines.polylines[l].points;
    for (std::size_t i = 1; i < points.size(); ++i) {
      const glm::dvec3 a = points[i - 1], b = points[i];
      const double length = glm::length(b - a);
      if (!(length > 0.0) || !std::isfinite(length)) continue;
      const glm::vec3 tangent((b - a) / length);
      vertices.push_back({glm::vec3(a), tangent, glm::vec4(colors[l][i - 1])});
      vertices.push_back({glm::vec3(b), tangent, glm::vec4(colors[l][i])});
    }
  }
  return vertices;
}

LinePass::LinePass(gpu::Context& context, gpu::CommandSubmitter& submitter, const Scene& scene, const Volume& volume,
                   const GeometryTarget& target, const TransitionModel* transition)
    : context_(context),
      submitter_(submitter),
      target_(target),
      width_(float(scene.lines.width)),
      interface_(context, lineInterface(target)),
      pipeline_(context, interface_, linePipeline(scene, target)),
      descriptors_(context, interface_),
      params_(context, sizeof(shader::GeometryParams), vk::BufferUsageFlagBits::eUniformBuffer,
              gpu::MemoryUsage::kUpload, "line parameters") {
  const gpu::DeviceLimits& limits = context.limits();
  if (width_ != 1.0f && (width_ < limits.lineWidthRange[0] || width_ > limits.lineWidthRange[1])) {
    fail("lines.width ", width_, " is outside the device's line widths [", limits.lineWidthRange[0], ", ",
         limits.lineWidthRange[1], "]");
  }
  fill(scene, volume, transition);
  descriptors_.bindUniformBuffer(shader::kGeometryBindingParams, params_.handle());
  if (target_.output == GeometryOutput::kOver) {
    descriptors_.bindStorageImage(shader::kGeometryBindingRayInfo, target_.frame->rayInfo().view());
  }
}

void LinePass::fill(const Scene& scene, const Volume& volume, const TransitionModel* transition) {
  const std::vector<LineVertex> vertices = lineVertices(scene, volume);
  staticVertices_ = uint32_t(vertices.size());
  trajectoryVertices_ = transition ? trajectoryVertexCount(*transition) : 0;
  const vk::DeviceSize bytes = vk::DeviceSize(staticVertices_ + trajectoryVertices_) * sizeof(LineVertex);
  // Grown, never shrunk: a new classification may hold more of the neighbourhood. Frames
  // are waited for, so no frame in flight reads the old buffer.
  if (!vertices_ || vertices_->size() < bytes) {
    vertices_ = std::make_unique<gpu::Buffer>(
        context_, std::max<vk::DeviceSize>(bytes, 4),
        vk::BufferUsageFlagBits::eVertexBuffer | vk::BufferUsageFlagBits::eTransferDst |
            (transition ? vk::BufferUsageFlagBits::eStorageBuffer : vk::BufferUsageFlags{}),
        gpu::MemoryUsage::kDeviceLocal, "line vertices");
  }
  if (!vertices.empty()) {
    gpu::uploadBuffer(context_, submitter_, *vertices_, std::as_bytes(std::span(vertices)),
                      {vk::PipelineStageFlagBits2::eVertexAttributeInput, vk::AccessFlagBits2::eVertexAttributeRead});
  }
  if (trajectoryVertices_ > 0) writeTrajectoryLines(context_, submitter_, *transition, *vertices_, staticVertices_);
}

void LinePass::reclassify(const Scene& scene, const Volume& volume, const TransitionModel* transition) {
  const bool trajectories = transition && scene.animation && scene.animation->trajectories;
  if (scene.lines.colorByValue || trajectories) fill(scene, volume, transition);
}

void LinePass::setFrame(const shader::GeometryParams& params) {
  params_.write(std::span<const shader::GeometryParams>(&params, 1));
}

void LinePass::record(const vk::raii::CommandBuffer& cmd) const {
  const std::vector<gpu::RenderTarget> targets = target_.renderTargets();
  const gpu::RenderingScope rendering(cmd, target_.extent(), targets);
  if (staticVertices_ + trajectoryVertices_ == 0) return;  // a neighbourhood the classification empties
  const vk::Buffer vertices = vertices_->handle();
  gpu::draw(cmd, pipeline_, descriptors_.handle(),
            {.extent = target_.extent(),
             .vertexBuffers = std::span(&vertices, 1),
             .count = staticVertices_ + trajectoryVertices_,
             .lineWidth = width_});
}

}  // namespace voltra::render
