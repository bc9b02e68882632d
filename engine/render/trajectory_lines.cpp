#include "render/trajectory_lines.hpp"

#include "core/error.hpp"
#include "gpu/compute_pipeline.hpp"
#include "render/line_pass.hpp"
#include "shaders/trajectory_lines_comp.spv.h"
#include "shared/trajectory_lines.h"

namespace voltra::render {

static_assert(sizeof(shader::TrajectorySource) == 40 && sizeof(LineVertex) == 40, "the shader's scalar layouts");

uint32_t trajectoryVertexCount(const TransitionModel& model) {
  return uint32_t(model.trajectories.sources.size()) * uint32_t(model.trajectories.segments) * 2u;
}

void writeTrajectoryLines(gpu::Context& context, gpu::CommandSubmitter& submitter, const TransitionModel& model,
                          const gpu::Buffer& vertices, uint32_t firstVertex) {
  const TrajectoryCurves& curves = model.trajectories;
  if (curves.sources.empty()) return;
  const vk::DeviceSize needed = (vk::DeviceSize(firstVertex) + trajectoryVertexCount(model)) * sizeof(LineVertex);
  if (needed > vertices.size())
    fail("trajectory lines: ", trajectoryVertexCount(model), " vertices from ", firstVertex, " overrun \"",
         vertices.name(), "\"");
  using vk::DescriptorType;
  const auto stage = vk::ShaderStageFlagBits::eCompute;
  const gpu::ShaderInterface interface(
      context, {.name = "trajectory lines",
                .bindings = {{shader::kTrajectoryBindingSources, DescriptorType::eStorageBuffer, 1, stage},
                             {shader::kTrajectoryBindingVertices, DescriptorType::eStorageBuffer, 1, stage}},
                .pushConstantStages = stage,
                .pushConstantBytes = sizeof(shader::TrajectoryLinesConstants)});
  gpu::ComputePipelineDesc desc{
      .name = "trajectory lines", .spirv = kTrajectoryLinesCompSpirv, .localSize = {64, 1, 1}};
  desc.constants.setInt(shader::kTrajectorySpecDegree, model.degree);
  const gpu::ComputePipeline pipeline(context, interface, desc);
  gpu::Buffer sources(context, curves.sources.size() * sizeof(shader::TrajectorySource),
                      vk::BufferUsageFlagBits::eStorageBuffer, gpu::MemoryUsage::kUpload, "trajectory sources");
  sources.write(std::span<const shader::TrajectorySource>(curves.sources));
  gpu::DescriptorSet descriptors(context, interface);
  descriptors.bindStorageBuffer(shader::kTrajectoryBindingSources, sources.handle());
  descriptors.bindStorageBuffer(shader::kTrajectoryBindingVertices, vertices.handle());
  const shader::TrajectoryLinesConstants constants{.lift = glm::vec3(model.liftWorld),
                                                   .outward = float(model.outward),
                                                   .centre = glm::vec3(model.volumeCentre),
                                                   .reverse = model.reverseCurve ? 1u : 0u,
                                                   .lines = uint32_t(curves.sources.size()),
                                                   .segments = uint32_t(curves.segments),
                                                   .firstVertex = firstVertex,
                                                   .pad = 0};
  submitter.submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
    gpu::dispatch(cmd, pipeline, descriptors.handle(), {constants.lines * constants.segments, 1, 1},
                  gpu::asBytes(constants));
    gpu::bufferBarrier(cmd, vertices.handle(),
                       {vk::PipelineStageFlagBits2::eComputeShader, vk::AccessFlagBits2::eShaderStorageWrite},
                       {vk::PipelineStageFlagBits2::eVertexAttributeInput | vk::PipelineStageFlagBits2::eCopy,
                        vk::AccessFlagBits2::eVertexAttributeRead | vk::AccessFlagBits2::eTransferRead});
  });
}

}  // namespace voltra::render
