// A compute pipeline over a shader interface, built from embedded SPIR-V and
// specialization constants. Constants 0..2 are always the local size (local_size_*_id in
// the shader).
#pragma once

#include <span>
#include <string>

#include "gpu/shader_interface.hpp"
#include "gpu/specialization_constants.hpp"
#include "gpu/vk.hpp"

namespace voltra::gpu {

class Context;

struct ComputePipelineDesc {
  std::string name;
  std::span<const uint32_t> spirv;
  vk::Extent3D localSize{8, 8, 1};
  SpecializationConstants constants;
};

class ComputePipeline {
 public:
  // `interface` must outlive the pipeline.
  ComputePipeline(Context& context, const ShaderInterface& interface, ComputePipelineDesc desc);

  vk::Pipeline handle() const { return *pipeline_; }
  const ShaderInterface& interface() const { return interface_; }
  vk::Extent3D localSize() const { return desc_.localSize; }
  const std::string& name() const { return desc_.name; }

 private:
  const ShaderInterface& interface_;
  ComputePipelineDesc desc_;
  vk::raii::Pipeline pipeline_{nullptr};
};

// The one choke point for dispatches: group counts come from the pipeline's local size
// (shaders bounds-check their invocation id), push constants are checked against the
// size the interface declared.
void dispatch(const vk::raii::CommandBuffer& cmd, const ComputePipeline& pipeline, vk::DescriptorSet set,
              vk::Extent3D invocations, std::span<const std::byte> pushConstants = {});

template <typename T>
std::span<const std::byte> asBytes(const T& value) {
  return std::as_bytes(std::span<const T, 1>(&value, 1));
}

}  // namespace voltra::gpu
