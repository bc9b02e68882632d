#include "gpu/graphics_pipeline.hpp"

#include "core/error.hpp"
#include "gpu/context.hpp"

namespace voltra::gpu {
namespace {

vk::PrimitiveTopology topologyOf(Topology topology) {
  switch (topology) {
    case Topology::kPoints: return vk::PrimitiveTopology::ePointList;
    case Topology::kLines: return vk::PrimitiveTopology::eLineList;
    case Topology::kLineStrip: return vk::PrimitiveTopology::eLineStrip;
    case Topology::kTriangles: return vk::PrimitiveTopology::eTriangleList;
  }
  return vk::PrimitiveTopology::ePointList;
}

vk::PipelineColorBlendAttachmentState blendStateOf(Blend blend) {
  const auto all = vk::ColorComponentFlagBits::eR | vk::ColorComponentFlagBits::eG | vk::ColorComponentFlagBits::eB |
                   vk::ColorComponentFlagBits::eA;
  vk::PipelineColorBlendAttachmentState state{.colorWriteMask = all};
  const auto enable = [&](vk::BlendFactor source, vk::BlendFactor destination) {
    state.blendEnable = VK_TRUE;
    state.srcColorBlendFactor = state.srcAlphaBlendFactor = source;
    state.dstColorBlendFactor = state.dstAlphaBlendFactor = destination;
    state.colorBlendOp = state.alphaBlendOp = vk::BlendOp::eAdd;
  };
  switch (blend) {
    case Blend::kReplace: break;
    case Blend::kPremultipliedOver: enable(vk::BlendFactor::eOne, vk::BlendFactor::eOneMinusSrcAlpha); break;
    case Blend::kAdditive: enable(vk::BlendFactor::eOne, vk::BlendFactor::eOne); break;
    case Blend::kTransmittance: enable(vk::BlendFactor::eZero, vk::BlendFactor::eOneMinusSrcColor); break;
  }
  return state;
}

vk::LineRasterizationModeEXT lineModeOf(LineRasterization mode) {
  switch (mode) {
    case LineRasterization::kDefault: return vk::LineRasterizationModeEXT::eDefault;
    case LineRasterization::kRectangular: return vk::LineRasterizationModeEXT::eRectangular;
    case LineRasterization::kBresenham: return vk::LineRasterizationModeEXT::eBresenham;
    case LineRasterization::kSmooth: return vk::LineRasterizationModeEXT::eRectangularSmooth;
  }
  return vk::LineRasterizationModeEXT::eDefault;
}

const char* lineModeName(LineRasterization mode) {
  switch (mode) {
    case LineRasterization::kDefault: return "default";
    case LineRasterization::kRectangular: return "rectangular";
    case LineRasterization::kBresenham: return "bresenham";
    case LineRasterization::kSmooth: return "smooth";
  }
  return "?";
}

bool supportsLineMode(const DeviceFeatures& features, LineRasterization mode) {
  switch (mode) {
    case LineRasterization::kDefault: return true;
    case LineRasterization::kRectangular: return features.rectangularLines;
    case LineRasterization::kBresenham: return features.bresenhamLines;
    case LineRasterization::kSmooth: return features.smoothLines;
  }
  return false;
}

}  // namespace

GraphicsPipeline::GraphicsPipeline(Context& context, const ShaderInterface& interface, GraphicsPipelineDesc desc)
    : interface_(interface), desc_(std::move(desc)) {
  const DeviceFeatures& features = context.features();
  if (!supportsLineMode(features, desc_.lineRasterization)) {
    fail("pipeline '", desc_.name, "': line rasterization \"", lineModeName(desc_.lineRasterization),
         "\" is not supported by device '", context.deviceName(), "' (VK_EXT_line_rasterization)");
  }
  const vk::raii::ShaderModule vertex(
      context.device(),
      vk::ShaderModuleCreateInfo{.codeSize = desc_.vertexSpirv.size_bytes(), .pCode = desc_.vertexSpirv.data()});
  const vk::raii::ShaderModule fragment(
      context.device(),
      vk::ShaderModuleCreateInfo{.codeSize = desc_.fragmentSpirv.size_bytes(), .pCode = desc_.fragmentSpirv.data()});
  const vk::SpecializationInfo vertexConstants = desc_.vertexConstants.info();
  const vk::SpecializationInfo fragmentConstants = desc_.fragmentConstants.info();
  const vk::PipelineShaderStageCreateInfo stages[] = {{.stage = vk::ShaderStageFlagBits::eVertex,
                                                       .module = *vertex,
                                                       .pName = "main",
                                                       .pSpecializationInfo = &vertexConstants},
                                                      {.stage = vk::ShaderStageFlagBits::eFragment,
                                                       .module = *fragment,
                                                       .pName = "main",
                                                       .pSpecializationInfo = &fragmentConstants}};
  const vk::PipelineVertexInputStateCreateInfo vertexInput{
      .vertexBindingDescriptionCount = static_cast<uint32_t>(desc_.vertexBindings.size()),
      .pVertexBindingDescriptions = desc_.vertexBindings.data(),
      .vertexAttributeDescriptionCount = static_cast<uint32_t>(desc_.vertexAttributes.size()),
      .pVertexAttributeDescriptions = desc_.vertexAttributes.data()};
  const vk::PipelineInputAssemblyStateCreateInfo inputAssembly{.topology = topologyOf(desc_.topology),
                                                               .primitiveRestartEnable = desc_.primitiveRestart};
  if (desc_.wideLines && !features.wideLines) {
    fail("pipeline '", desc_.name, "': lines wider than 1 pixel need the wideLines feature, which device '",
         context.deviceName(), "' lacks");
  }
  const vk::PipelineViewportStateCreateInfo viewport{.viewportCount = 1, .scissorCount = 1};
  const vk::PipelineRasterizationLineStateCreateInfoEXT lineState{.lineRasterizationMode =
                                                                      lineModeOf(desc_.lineRasterization)};
  const vk::PipelineRasterizationStateCreateInfo rasterization{
      .pNext = desc_.lineRasterization != LineRasterization::kDefault ? &lineState : nullptr,
      .polygonMode = vk::PolygonMode::eFill,
      .cullMode = vk::CullModeFlagBits::eNone,
      .frontFace = vk::FrontFace::eCounterClockwise,
      .lineWidth = 1.0f};
  const vk::PipelineMultisampleStateCreateInfo multisample{.rasterizationSamples = vk::SampleCountFlagBits::e1};
  std::vector<vk::PipelineColorBlendAttachmentState> blends;
  std::vector<vk::Format> formats;
  for (const ColorAttachment& attachment : desc_.colorAttachments) {
    blends.push_back(blendStateOf(attachment.blend));
    formats.push_back(attachment.format);
  }
  const vk::PipelineColorBlendStateCreateInfo colorBlend{.attachmentCount = static_cast<uint32_t>(blends.size()),
                                                         .pAttachments = blends.data()};
  std::vector<vk::DynamicState> dynamic = {vk::DynamicState::eViewport, vk::DynamicState::eScissor};
  if (desc_.wideLines) dynamic.push_back(vk::DynamicState::eLineWidth);
  const vk::PipelineDynamicStateCreateInfo dynamicState{.dynamicStateCount = static_cast<uint32_t>(dynamic.size()),
                                                        .pDynamicStates = dynamic.data()};
  const vk::PipelineRenderingCreateInfo rendering{.colorAttachmentCount = static_cast<uint32_t>(formats.size()),
                                                  .pColorAttachmentFormats = formats.data()};
  pipeline_ = vk::raii::Pipeline(context.device(), nullptr,
                                 vk::GraphicsPipelineCreateInfo{.pNext = &rendering,
                                                                .stageCount = 2,
                                                                .pStages = stages,
                                                                .pVertexInputState = &vertexInput,
                                                                .pInputAssemblyState = &inputAssembly,
                                                                .pViewportState = &viewport,
                                                                .pRasterizationState = &rasterization,
                                                                .pMultisampleState = &multisample,
                                                                .pColorBlendState = &colorBlend,
                                                                .pDynamicState = &dynamicState,
                                                                .layout = interface_.layout()});
  context.setName(*pipeline_, desc_.name);
}

void draw(const vk::raii::CommandBuffer& cmd, const GraphicsPipeline& pipeline, vk::DescriptorSet set,
          const DrawCall& call) {
  const ShaderInterface& interface = pipeline.interface();
  if (call.pushConstants.size() != interface.pushConstantBytes()) {
    fail("draw of '", pipeline.name(), "' with ", call.pushConstants.size(),
         " bytes of push constants; the layout has ", interface.pushConstantBytes());
  }
  if (call.vertexBuffers.size() != pipeline.desc().vertexBindings.size()) {
    fail("draw of '", pipeline.name(), "' with ", call.vertexBuffers.size(), " vertex buffers; the pipeline reads ",
         pipeline.desc().vertexBindings.size());
  }
  if (call.count == 0) return;
  cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, pipeline.handle());
  cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, interface.layout(), 0, set, {});
  if (!call.pushConstants.empty()) {
    cmd.pushConstants<std::byte>(interface.layout(), interface.pushConstantStages(), 0, call.pushConstants);
  }
  cmd.setViewport(0, vk::Viewport{.x = 0.0f,
                                  .y = 0.0f,
                                  .width = float(call.extent.width),
                                  .height = float(call.extent.height),
                                  .minDepth = 0.0f,
                                  .maxDepth = 1.0f});
  cmd.setScissor(0, vk::Rect2D{.offset = {0, 0}, .extent = call.extent});
  if (pipeline.desc().wideLines) cmd.setLineWidth(call.lineWidth);
  if (!call.vertexBuffers.empty()) {
    const std::vector<vk::DeviceSize> offsets(call.vertexBuffers.size(), 0);
    cmd.bindVertexBuffers(0, call.vertexBuffers, offsets);
  }
  if (call.indexBuffer) {
    cmd.bindIndexBuffer(call.indexBuffer, 0, vk::IndexType::eUint32);
    cmd.drawIndexed(call.count, call.instances, call.first, 0, 0);
  } else {
    cmd.draw(call.count, call.instances, call.first, 0);
  }
}

}  // namespace voltra::gpu
