#include "gpu/compute_pipeline.hpp"

#include <cstring>
#include <map>

#include "core/error.hpp"
#include "gpu/context.hpp"

namespace voltra::gpu {

void SpecializationConstants::setUint(uint32_t id, uint32_t value) {
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (entries_[i].constantID == id) {
      data_[i] = value;
      return;
    }
  }
  entries_.push_back({.constantID = id, .offset = static_cast<uint32_t>(data_.size() * 4), .size = 4});
  data_.push_back(value);
}

void SpecializationConstants::setInt(uint32_t id, int32_t value) { setUint(id, static_cast<uint32_t>(value)); }

void SpecializationConstants::setFloat(uint32_t id, float value) {
  uint32_t bits;
  std::memcpy(&bits, &value, 4);
  setUint(id, bits);
}

vk::SpecializationInfo SpecializationConstants::info() const {
  return {.mapEntryCount = static_cast<uint32_t>(entries_.size()),
          .pMapEntries = entries_.data(),
          .dataSize = data_.size() * 4,
          .pData = data_.data()};
}

ComputePipeline::ComputePipeline(Context& context, ComputePipelineDesc desc) : desc_(std::move(desc)) {
  if (desc_.pushConstantBytes > context.limits().maxPushConstantsSize) {
    fail("pipeline '", desc_.name, "' needs ", desc_.pushConstantBytes, " bytes of push constants; the device allows ",
         context.limits().maxPushConstantsSize);
  }
  const auto& local = desc_.localSize;
  if (local.width * local.height * local.depth > context.limits().maxComputeWorkGroupInvocations) {
    fail("pipeline '", desc_.name, "': local size ", local.width, "x", local.height, "x", local.depth,
         " exceeds maxComputeWorkGroupInvocations=", context.limits().maxComputeWorkGroupInvocations);
  }
  desc_.constants.setUint(0, local.width);
  desc_.constants.setUint(1, local.height);
  desc_.constants.setUint(2, local.depth);

  setLayout_ = vk::raii::DescriptorSetLayout(
      context.device(), vk::DescriptorSetLayoutCreateInfo{.bindingCount = static_cast<uint32_t>(desc_.bindings.size()),
                                                          .pBindings = desc_.bindings.data()});
  const vk::PushConstantRange pushRange{
      .stageFlags = vk::ShaderStageFlagBits::eCompute, .offset = 0, .size = desc_.pushConstantBytes};
  layout_ = vk::raii::PipelineLayout(
      context.device(), vk::PipelineLayoutCreateInfo{.setLayoutCount = 1,
                                                     .pSetLayouts = &*setLayout_,
                                                     .pushConstantRangeCount = desc_.pushConstantBytes ? 1u : 0u,
                                                     .pPushConstantRanges = &pushRange});
  const vk::raii::ShaderModule module(
      context.device(), vk::ShaderModuleCreateInfo{.codeSize = desc_.spirv.size_bytes(), .pCode = desc_.spirv.data()});
  const auto specialization = desc_.constants.info();
  pipeline_ = vk::raii::Pipeline(context.device(), nullptr,
                                 vk::ComputePipelineCreateInfo{.stage = {.stage = vk::ShaderStageFlagBits::eCompute,
                                                                         .module = *module,
                                                                         .pName = "main",
                                                                         .pSpecializationInfo = &specialization},
                                                               .layout = *layout_});
  context.setName(*pipeline_, desc_.name);
  context.setName(*layout_, desc_.name + " layout");
}

void dispatch(const vk::raii::CommandBuffer& cmd, const ComputePipeline& pipeline, vk::DescriptorSet set,
              vk::Extent3D invocations, std::span<const std::byte> pushConstants) {
  if (pushConstants.size() != pipeline.pushConstantBytes()) {
    fail("dispatch of '", pipeline.name(), "' with ", pushConstants.size(), " bytes of push constants; the layout has ",
         pipeline.pushConstantBytes());
  }
  const auto local = pipeline.localSize();
  const auto groups = [](uint32_t count, uint32_t size) { return (count + size - 1) / size; };
  cmd.bindPipeline(vk::PipelineBindPoint::eCompute, pipeline.handle());
  cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, pipeline.layout(), 0, set, {});
  if (!pushConstants.empty()) {
    cmd.pushConstants<std::byte>(pipeline.layout(), vk::ShaderStageFlagBits::eCompute, 0, pushConstants);
  }
  cmd.dispatch(groups(invocations.width, local.width), groups(invocations.height, local.height),
               groups(invocations.depth, local.depth));
}

DescriptorSet::DescriptorSet(Context& context, const ComputePipeline& pipeline) : context_(context) {
  std::map<vk::DescriptorType, uint32_t> counts;
  for (const auto& binding : pipeline.bindings()) counts[binding.descriptorType] += binding.descriptorCount;
  std::vector<vk::DescriptorPoolSize> sizes;
  for (const auto& [type, count] : counts) sizes.push_back({.type = type, .descriptorCount = count});
  pool_ = vk::raii::DescriptorPool(
      context.device(), vk::DescriptorPoolCreateInfo{.flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
                                                     .maxSets = 1,
                                                     .poolSizeCount = static_cast<uint32_t>(sizes.size()),
                                                     .pPoolSizes = sizes.data()});
  const vk::DescriptorSetLayout layout = pipeline.setLayout();
  vk::raii::DescriptorSets sets(
      context.device(),
      vk::DescriptorSetAllocateInfo{.descriptorPool = *pool_, .descriptorSetCount = 1, .pSetLayouts = &layout});
  set_ = std::move(sets.front());
  context.setName(*set_, pipeline.name() + " descriptors");
}

void DescriptorSet::write(uint32_t binding, vk::DescriptorType type, const vk::DescriptorImageInfo* image,
                          const vk::DescriptorBufferInfo* buffer) {
  context_.device().updateDescriptorSets(vk::WriteDescriptorSet{.dstSet = *set_,
                                                                .dstBinding = binding,
                                                                .descriptorCount = 1,
                                                                .descriptorType = type,
                                                                .pImageInfo = image,
                                                                .pBufferInfo = buffer},
                                         {});
}

void DescriptorSet::bindSampledImage(uint32_t binding, vk::ImageView view, vk::Sampler sampler) {
  const vk::DescriptorImageInfo info{
      .sampler = sampler, .imageView = view, .imageLayout = vk::ImageLayout::eShaderReadOnlyOptimal};
  write(binding, vk::DescriptorType::eCombinedImageSampler, &info, nullptr);
}

void DescriptorSet::bindStorageImage(uint32_t binding, vk::ImageView view) {
  const vk::DescriptorImageInfo info{.imageView = view, .imageLayout = vk::ImageLayout::eGeneral};
  write(binding, vk::DescriptorType::eStorageImage, &info, nullptr);
}

void DescriptorSet::bindStorageBuffer(uint32_t binding, vk::Buffer buffer) {
  const vk::DescriptorBufferInfo info{.buffer = buffer, .offset = 0, .range = VK_WHOLE_SIZE};
  write(binding, vk::DescriptorType::eStorageBuffer, nullptr, &info);
}

void DescriptorSet::bindUniformBuffer(uint32_t binding, vk::Buffer buffer) {
  const vk::DescriptorBufferInfo info{.buffer = buffer, .offset = 0, .range = VK_WHOLE_SIZE};
  write(binding, vk::DescriptorType::eUniformBuffer, nullptr, &info);
}

}  // namespace voltra::gpu
