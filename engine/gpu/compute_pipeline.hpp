// A compute pipeline with its descriptor set layout and pipeline layout, built from
// embedded SPIR-V and specialization constants. Variants are specialization constants:
// the driver folds them before compiling, so code a scene does not use is not in the
// pipeline. Constants 0..2 are always the local size (local_size_*_id in the shader).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "gpu/vk.hpp"

namespace voltra::gpu {

class Context;

class SpecializationConstants {
 public:
  void setUint(uint32_t id, uint32_t value);
  void setInt(uint32_t id, int32_t value);
  void setFloat(uint32_t id, float value);
  void setBool(uint32_t id, bool value) { setUint(id, value ? VK_TRUE : VK_FALSE); }
  vk::SpecializationInfo info() const;

 private:
  std::vector<vk::SpecializationMapEntry> entries_;
  std::vector<uint32_t> data_;
};

struct ComputePipelineDesc {
  std::string name;
  std::span<const uint32_t> spirv;
  std::vector<vk::DescriptorSetLayoutBinding> bindings;  // set 0
  uint32_t pushConstantBytes = 0;
  vk::Extent3D localSize{8, 8, 1};
  SpecializationConstants constants;
};

class ComputePipeline {
 public:
  ComputePipeline(Context& context, ComputePipelineDesc desc);

  vk::Pipeline handle() const { return *pipeline_; }
  vk::PipelineLayout layout() const { return *layout_; }
  vk::DescriptorSetLayout setLayout() const { return *setLayout_; }
  const std::vector<vk::DescriptorSetLayoutBinding>& bindings() const { return desc_.bindings; }
  vk::Extent3D localSize() const { return desc_.localSize; }
  uint32_t pushConstantBytes() const { return desc_.pushConstantBytes; }
  const std::string& name() const { return desc_.name; }

 private:
  ComputePipelineDesc desc_;
  vk::raii::DescriptorSetLayout setLayout_{nullptr};
  vk::raii::PipelineLayout layout_{nullptr};
  vk::raii::Pipeline pipeline_{nullptr};
};

// The one choke point for dispatches: group counts come from the pipeline's local size
// (shaders bounds-check their invocation id), push constants are checked against the
// size the layout declared.
void dispatch(const vk::raii::CommandBuffer& cmd, const ComputePipeline& pipeline, vk::DescriptorSet set,
              vk::Extent3D invocations, std::span<const std::byte> pushConstants = {});

template <typename T>
std::span<const std::byte> asBytes(const T& value) {
  return std::as_bytes(std::span<const T, 1>(&value, 1));
}

// A descriptor pool holding exactly one set for one pipeline's layout.
class DescriptorSet {
 public:
  DescriptorSet(Context& context, const ComputePipeline& pipeline);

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
