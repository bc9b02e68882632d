// A graphics pipeline over a shader interface, for dynamic rendering (no render pass):
// vertex and fragment stages from embedded SPIR-V with specialization constants per stage,
// a topology, vertex input, colour attachments with a blend state each, and the line
// rasterization the draw needs. Viewport and scissor (and line width) are set per draw.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "gpu/shader_interface.hpp"
#include "gpu/specialization_constants.hpp"
#include "gpu/vk.hpp"

namespace voltra::gpu {

class Context;

enum class Topology { kPoints, kLines, kLineStrip, kTriangles };

// How a fragment's output meets the attachment (all colours premultiplied).
enum class Blend {
  kReplace,            // no blending
  kPremultipliedOver,  // dst = src + (1 - src.a) dst
  kAdditive,           // dst = src + dst
  kTransmittance,      // dst = (1 - src) dst: products of (1 - alpha), for order-independent transparency
};

// VK_EXT_line_rasterization's modes; kDefault is the device's own (no extension needed).
enum class LineRasterization { kDefault, kRectangular, kBresenham, kSmooth };

struct ColorAttachment {
  vk::Format format = vk::Format::eR32G32B32A32Sfloat;
  Blend blend = Blend::kReplace;
};

struct GraphicsPipelineDesc {
  std::string name;
  std::span<const uint32_t> vertexSpirv;
  std::span<const uint32_t> fragmentSpirv;
  SpecializationConstants vertexConstants;
  SpecializationConstants fragmentConstants;
  Topology topology = Topology::kPoints;
  bool primitiveRestart = false;  // strips only: index 0xFFFFFFFF ends a strip
  std::vector<vk::VertexInputBindingDescription> vertexBindings;
  std::vector<vk::VertexInputAttributeDescription> vertexAttributes;
  std::vector<ColorAttachment> colorAttachments;
  LineRasterization lineRasterization = LineRasterization::kDefault;
  bool wideLines = false;  // the line width is a dynamic state (needs the wideLines feature above 1)
};

class GraphicsPipeline {
 public:
  // `interface` must outlive the pipeline. Throws naming the feature a desc needs and the
  // device lacks (a line mode, wide lines).
  GraphicsPipeline(Context& context, const ShaderInterface& interface, GraphicsPipelineDesc desc);

  vk::Pipeline handle() const { return *pipeline_; }
  const ShaderInterface& interface() const { return interface_; }
  const GraphicsPipelineDesc& desc() const { return desc_; }
  const std::string& name() const { return desc_.name; }

 private:
  const ShaderInterface& interface_;
  GraphicsPipelineDesc desc_;
  vk::raii::Pipeline pipeline_{nullptr};
};

// One draw: vertices [first, first + count) of the bound buffers, or with an index buffer
// the indices [first, first + count) of it (32-bit).
struct DrawCall {
  vk::Extent2D extent;                        // viewport and scissor: the whole attachment
  std::span<const vk::Buffer> vertexBuffers;  // one per vertex binding, offset 0
  vk::Buffer indexBuffer = nullptr;
  uint32_t count = 0;
  uint32_t first = 0;
  uint32_t instances = 1;
  float lineWidth = 1.0f;  // with GraphicsPipelineDesc::wideLines
  std::span<const std::byte> pushConstants;
};

// The one choke point for draws, as dispatch() is for compute: checks the push constants
// and vertex buffers against the pipeline, sets the dynamic state, binds and draws. Must
// be recorded inside a RenderingScope whose attachments match the pipeline's.
void draw(const vk::raii::CommandBuffer& cmd, const GraphicsPipeline& pipeline, vk::DescriptorSet set,
          const DrawCall& call);

}  // namespace voltra::gpu
