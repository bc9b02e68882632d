#include "gpu/shader_interface.hpp"

#include <map>

#include "core/error.hpp"
#include "gpu/context.hpp"

namespace voltra::gpu {

ShaderInterface::ShaderInterface(Context& context, ShaderInterfaceDesc desc) : desc_(std::move(desc)) {
  if (desc_.pushConstantBytes > context.limits().maxPushConstantsSize) {
    fail("shaders '", desc_.name, "' need ", desc_.pushConstantBytes, " bytes of push constants; the device allows ",
         context.limits().maxPushConstantsSize);
  }
  setLayout_ = vk::raii::DescriptorSetLayout(
      context.device(), vk::DescriptorSetLayoutCreateInfo{.bindingCount = static_cast<uint32_t>(desc_.bindings.size()),
                                                          .pBindings = desc_.bindings.data()});
  const vk::PushConstantRange pushRange{
      .stageFlags = desc_.pushConstantStages, .offset = 0, .size = desc_.pushConstantBytes};
  layout_ = vk::raii::PipelineLayout(
      context.device(), vk::PipelineLayoutCreateInfo{.setLayoutCount = 1,
                                                     .pSetLayouts = &*setLayout_,
                                                     .pushConstantRangeCount = desc_.pushConstantBytes ? 1u : 0u,
                                                     .pPushConstantRanges = &pushRange});
  context.setName(*layout_, desc_.name + " layout");
}

DescriptorSet::DescriptorSet(Context& context, const ShaderInterface& interface) : context_(context) {
  std::map<vk::DescriptorType, uint32_t> counts;
  for (const auto& binding : interface.bindings()) counts[binding.descriptorType] += binding.descriptorCount;
  std::vector<vk::DescriptorPoolSize> sizes;
  for (const auto& [type, count] : counts) sizes.push_back({.type = type, .descriptorCount = count});
  pool_ = vk::raii::DescriptorPool(
      context.device(), vk::DescriptorPoolCreateInfo{.flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
                                                     .maxSets = 1,
                                                     .poolSizeCount = static_cast<uint32_t>(sizes.size()),
                                                     .pPoolSizes = sizes.data()});
  const vk::DescriptorSetLayout layout = interface.setLayout();
  vk::raii::DescriptorSets sets(
      context.device(),
      vk::DescriptorSetAllocateInfo{.descriptorPool = *pool_, .descriptorSetCount = 1, .pSetLayouts = &layout});
  set_ = std::move(sets.front());
  context.setName(*set_, interface.name() + " descriptors");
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
