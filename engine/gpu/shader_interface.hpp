// What a pipeline's shaders bind, independent of the pipeline kind: the descriptor set
// layout of set 0 and the pipeline layout with its push-constant range. Compute and
// graphics pipelines both take one; descriptor sets are allocated for one.
#pragma once

#include <string>
#include <vector>

#include "gpu/vk.hpp"

namespace voltra::gpu {

class Context;

struct ShaderInterfaceDesc {
  std::string name;
  std::vector<vk::DescriptorSetLayoutBinding> bindings;  // set 0
  vk::ShaderStageFlags pushConstantStages;
  uint32_t pushConstantBytes = 0;
};

class ShaderInterface {
 public:
  ShaderInterface(Context& context, ShaderInterfaceDesc desc);

  vk::DescriptorSetLayout setLayout() const { return *setLayout_; }
  vk::PipelineLayout layout() const { return *layout_; }
  const std::vector<vk::DescriptorSetLayoutBinding>& bindings() const { return desc_.bindings; }
  vk::ShaderStageFlags pushConstantStages() const { return desc_.pushConstantStages; }
  uint32_t pushConstantBytes() const { return desc_.pushConstantBytes; }
  const std::string& name() const { return desc_.name; }

 private:
  ShaderInterfaceDesc desc_;
  vk::raii::DescriptorSetLayout setLayout_{nullptr};
  vk::raii::PipelineLayout layout_{nullptr};
};

// A descriptor pool holding exactly one set of an interface's layout.
class DescriptorSet {
 public:
  DescriptorSet(Context& context, const ShaderInterface& interface);

  vk::DescriptorSet handle() const { return *set_; }
  void bindSampledImage(uint32_t binding, vk::ImageView view, vk::Sampler sampler);
  void bindStorageImage(uint32_t binding, vk::ImageView view);
  void bindStorageBuffer(uint32_t binding, vk::Buffer buffer);
  void bindUniformBuffer(uint32_t binding, vk::Buffer buffer);

 private:
  void write(uint32_t binding, vk::DescriptorType type, const vk::DescriptorImageInfo* image,
             const vk::DescriptorBufferInfo* buffer);

  Context& context_;
  vk::raii::DescriptorPool pool_{nullptr};
  vk::raii::DescriptorSet set_{nullptr};
};

}  // namespace voltra::gpu
