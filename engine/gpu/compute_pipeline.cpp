#include "gpu/compute_pipeline.hpp"

#include "core/error.hpp"
#include "gpu/context.hpp"

namespace voltra::gpu {

ComputePipeline::ComputePipeline(Context& context, const ShaderInterface& interface, ComputePipelineDesc desc)
    : interface_(interface), desc_(std::move(desc)) {
  const auto& local = desc_.localSize;
  if (local.width * local.height * local.depth > context.limits().maxComputeWorkGroupInvocations) {
    fail("pipeline '", desc_.name, "': local size ", local.width, "x", local.height, "x", local.depth,
         " exceeds maxComputeWorkGroupInvocations=", context.limits().maxComputeWorkGroupInvocations);
  }
  desc_.constants.setUint(0, local.width);
  desc_.constants.setUint(1, local.height);
  desc_.constants.setUint(2, local.depth);
  const vk::raii::ShaderModule module(
      context.device(), vk::ShaderModuleCreateInfo{.codeSize = desc_.spirv.size_bytes(), .pCode = desc_.spirv.data()});
  const auto specialization = desc_.constants.info();
  pipeline_ = vk::raii::Pipeline(context.device(), nullptr,
                                 vk::ComputePipelineCreateInfo{.stage = {.stage = vk::ShaderStageFlagBits::eCompute,
                                                                         .module = *module,
                                                                         .pName = "main",
                                                                         .pSpecializationInfo = &specialization},
                                                               .layout = interface_.layout()});
  context.setName(*pipeline_, desc_.name);
}

void dispatch(const vk::raii::CommandBuffer& cmd, const ComputePipeline& pipeline, vk::DescriptorSet set,
              vk::Extent3D invocations, std::span<const std::byte> pushConstants) {
  const ShaderInterface& interface = pipeline.interface();
  if (pushConstants.size() != interface.pushConstantBytes()) {
    fail("dispatch of '", pipeline.name(), "' with ", pushConstants.size(), " bytes of push constants; the layout has ",
         interface.pushConstantBytes());
  }
  const auto local = pipeline.localSize();
  const auto groups = [](uint32_t count, uint32_t size) { return (count + size - 1) / size; };
  cmd.bindPipeline(vk::PipelineBindPoint::eCompute, pipeline.handle());
  cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, interface.layout(), 0, set, {});
  if (!pushConstants.empty()) {
    cmd.pushConstants<std::byte>(interface.layout(), interface.pushConstantStages(), 0, pushConstants);
  }
  cmd.dispatch(groups(invocations.width, local.width), groups(invocations.height, local.height),
               groups(invocations.depth, local.depth));
}

}  // namespace voltra::gpu
