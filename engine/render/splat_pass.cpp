#include "render/splat_pass.hpp"

#include <array>
#include <cmath>

#include "core/error.hpp"
#include "gpu/rendering.hpp"
#include "gpu/staging.hpp"
#include "render/splat_order.hpp"
#include "shaders/splat_layer_frag.spv.h"
#include "shaders/splat_oit_frag.spv.h"
#include "shaders/splat_over_frag.spv.h"
#include "shaders/splat_stack_layer_frag.spv.h"
#include "shaders/splat_stack_oit_frag.spv.h"
#include "shaders/splat_stack_over_frag.spv.h"
#include "shaders/splat_stack_vert.spv.h"
#include "shaders/splat_transition_vert.spv.h"
#include "shaders/splat_vert.spv.h"
#include "volume/volume.hpp"

namespace voltra::render {
namespace {

static_assert(sizeof(shader::SplatRecord) == 20, "the vertex layout below");
static_assert(sizeof(shader::TransitionRecord) == 28, "the vertex layout below");
static_assert(sizeof(shader::StackRecord) == 20, "the vertex layout below");

// A splat's fragment stage for its target; a stack's (lib/splat_stack.glsl) with `stack`.
std::span<const uint32_t> fragmentStage(GeometryOutput output, bool stack) {
  using Stage = std::span<const uint32_t>;
  switch (output) {
    case GeometryOutput::kLayer: return stack ? Stage(kSplatStackLayerFragSpirv) : Stage(kSplatLayerFragSpirv);
    case GeometryOutput::kOit: return stack ? Stage(kSplatStackOitFragSpirv) : Stage(kSplatOitFragSpirv);
    case GeometryOutput::kOver: return stack ? Stage(kSplatStackOverFragSpirv) : Stage(kSplatOverFragSpirv);
  }
  return kSplatLayerFragSpirv;
}

gpu::ShaderInterfaceDesc splatInterface(const GeometryTarget& target, bool transition) {
  using vk::DescriptorType;
  using Stage = vk::ShaderStageFlagBits;
  gpu::ShaderInterfaceDesc desc{
      .name = "splats",
      .bindings = {
          {shader::kGeometryBindingParams, DescriptorType::eUniformBuffer, 1, Stage::eVertex | Stage::eFragment},
          {shader::kGeometryBindingTransfer, DescriptorType::eCombinedImageSampler, 1, Stage::eVertex}}};
  if (target.output == GeometryOutput::kOver) {
    desc.bindings.push_back({shader::kGeometryBindingRayInfo, DescriptorType::eStorageImage, 1, Stage::eFragment});
  }
  if (transition) {
    desc.bindings.push_back({shader::kGeometryBindingTransition, DescriptorType::eStorageBuffer, 1, Stage::eVertex});
    desc.bindings.push_back(
        {shader::kGeometryBindingHighlight, DescriptorType::eCombinedImageSampler, 1, Stage::eVertex});
  }
  return desc;
}

uint32_t splatKernel(const Scene& scene) {
  return scene.splats.kernel == SplatKernel::kGaussian ? shader::kSplatKernelGaussian : shader::kSplatKernelFlat;
}

int shininessPower(const Scene& scene) {
  const double n = scene.shading.shininess;
  return scene.shading.enabled && n >= 1.0 && n <= 255.0 && n == std::floor(n) ? int(n) : 0;
}

gpu::GraphicsPipelineDesc splatPipeline(const Scene& scene, const GeometryTarget& target, int trajectoryDegree,
                                        bool highlight) {
  gpu::GraphicsPipelineDesc desc{
      .name = trajectoryDegree > 0 ? "transition splats" : "splats",
      .vertexSpirv = trajectoryDegree > 0 ? std::span<const uint32_t>(kSplatTransitionVertSpirv)
                                          : std::span<const uint32_t>(kSplatVertSpirv),
      .fragmentSpirv = fragmentStage(target.output, false),
      .topology = gpu::Topology::kPoints,
      .vertexBindings = {{.binding = 0,
                          .stride = sizeof(shader::SplatRecord),
                          .inputRate = vk::VertexInputRate::eVertex}},
      .vertexAttributes = {{.location = 0, .binding = 0, .format = vk::Format::eR32Uint, .offset = 0},
                           {.location = 1, .binding = 0, .format = vk::Format::eR32Sfloat, .offset = 4},
                           {.location = 2, .binding = 0, .format = vk::Format::eR32G32B32Sfloat, .offset = 8}},
      .colorAttachments = target.attachments()};
  if (trajectoryDegree > 0) {
    // A moving splat starts at its record's origin; its voxel index finds its highlight.
    desc.vertexBindings.push_back(
        {.binding = 1, .stride = sizeof(shader::TransitionRecord), .inputRate = vk::VertexInputRate::eVertex});
    desc.vertexAttributes.push_back({.location = 3, .binding = 1, .format = vk::Format::eR32G32B32Sfloat, .offset = 0});
    desc.vertexAttributes.push_back(
        {.location = 4, .binding = 1, .format = vk::Format::eR32G32B32Sfloat, .offset = 12});
    desc.vertexAttributes.push_back({.location = 5, .binding = 1, .format = vk::Format::eR32Uint, .offset = 24});
    desc.vertexConstants.setInt(shader::kSplatSpecTrajectoryDegree, trajectoryDegree);
    desc.vertexConstants.setBool(shader::kSplatSpecHighlight, highlight);
  }
  desc.vertexConstants.setBool(shader::kGeometrySpecShading, scene.shading.enabled);
  desc.vertexConstants.setBool(shader::kGeometrySpecHeadlight, scene.light.type == LightType::kHeadlight);
  desc.vertexConstants.setBool(shader::kGeometrySpecPerspective, scene.camera.projection == Projection::kPerspective);
  desc.vertexConstants.setInt(shader::kGeometrySpecShininessPower, shininessPower(scene));
  desc.vertexConstants.setBool(shader::kSplatSpecSubset, scene.splats.budget.has_value());
  desc.fragmentConstants.setInt(shader::kSplatSpecKernel, splatKernel(scene));
  return desc;
}

// Stacks of splats at rest: a record per stack and its members at rest, a second binding.
gpu::GraphicsPipelineDesc stackPipeline(const Scene& scene, const GeometryTarget& target, bool highlight) {
  gpu::GraphicsPipelineDesc desc{
      .name = "splat stacks",
      .vertexSpirv = kSplatStackVertSpirv,
      .fragmentSpirv = fragmentStage(target.output, true),
      .topology = gpu::Topology::kPoints,
      .vertexBindings = {{.binding = 0,
                          .stride = sizeof(shader::StackRecord),
                          .inputRate = vk::VertexInputRate::eVertex},
                         {.binding = 1, .stride = sizeof(uint32_t), .inputRate = vk::VertexInputRate::eVertex}},
      .vertexAttributes = {{.location = 0, .binding = 0, .format = vk::Format::eR32G32B32Sfloat, .offset = 0},
                           {.location = 1, .binding = 0, .format = vk::Format::eR32Sfloat, .offset = 12},
                           {.location = 2, .binding = 0, .format = vk::Format::eR32Uint, .offset = 16},
                           {.location = 3, .binding = 1, .format = vk::Format::eR32Uint, .offset = 0}},
      .colorAttachments = target.attachments()};
  desc.vertexConstants.setBool(shader::kGeometrySpecPerspective, scene.camera.projection == Projection::kPerspective);
  desc.vertexConstants.setBool(shader::kSplatSpecHighlight, highlight);
  desc.fragmentConstants.setInt(shader::kSplatSpecKernel, splatKernel(scene));
  return desc;
}

// The raycaster's depth metric of each splat's centre, in double (the order is the host's).
std::vector<float> splatDepths(const std::vector<shader::SplatRecord>& splats, const shader::GeometryParams& p,
                               bool perspective) {
  std::vector<float> depths(splats.size());
  const glm::dvec3 eye(p.eye), forward(p.forward), origin(p.volumeOrigin);
  const glm::dmat3 a(glm::dvec3(p.indexToWorld[0]), glm::dvec3(p.indexToWorld[1]), glm::dvec3(p.indexToWorld[2]));
  const glm::ivec3 dims = p.volumeDims;
  for (std::size_t i = 0; i < splats.size(); ++i) {
    const glm::dvec3 d = origin + a * (glm::dvec3(Volume::gridOf(splats[i].voxel, dims)) + 0.5) - eye;
    depths[i] = float(perspective ? glm::length(d) : glm::dot(d, forward));
  }
  return depths;
}

}  // namespace

SplatPass::SplatPass(gpu::Context& context, gpu::CommandSubmitter& submitter, const Scene& scene,
                     const TransferTable& table, const gpu::Sampler& tableSampler, const GeometryTarget& target,
                     int trajectoryDegree, const MaskImage* highlight)
    : context_(context),
      submitter_(submitter),
      target_(target),
      trajectoryDegree_(trajectoryDegree),
      tableSampler_(tableSampler),
      highlight_(highlight),
      sorted_(scene.splats.blend == SplatBlend::kSorted),
      perspective_(scene.camera.projection == Projection::kPerspective),
      interface_(context, splatInterface(target, trajectoryDegree > 0)),
      pipeline_(context, interface_,
                splatPipeline(scene, target, trajectoryDegree, scene.neighbourhoodHighlight() != nullptr)),
      stacked_(trajectoryDegree > 0 && stacksSplats(scene)),
      descriptors_(context, interface_),
      params_(context, sizeof(shader::GeometryParams), vk::BufferUsageFlagBits::eUniformBuffer,
              gpu::MemoryUsage::kUpload, "splat parameters"),
      subsetStage_(scene.splats.budget.has_value()),
      budget_(scene.splats.budget),
      reuseArrived_(trajectoryDegree > 0 && scene.splats.reuseArrived && !sorted_ &&
                    target.output != GeometryOutput::kOver && !stacked_) {
  if (stacked_)
    stackPipeline_.emplace(context, interface_,
                           stackPipeline(scene, target, scene.neighbourhoodHighlight() != nullptr));
  descriptors_.bindUniformBuffer(shader::kGeometryBindingParams, params_.handle());
  descriptors_.bindSampledImage(shader::kGeometryBindingTransfer, table.image().view(), tableSampler.handle());
  if (target_.output == GeometryOutput::kOver) {
    descriptors_.bindStorageImage(shader::kGeometryBindingRayInfo, target_.frame->rayInfo().view());
  }
  if (trajectoryDegree > 0 && !highlight) fail("transition splats without a highlight mask to bind");
}

void SplatPass::setSplats(const SplatSet& splats, const std::vector<shader::TransitionRecord>& transition, int levels,
                          const SplatStacks& stacks) {
  splats_ = splats.splats;
  arrived_.invalidate();
  drawFirst_ = 0;
  atDestination_ = 0;
  stacksDrawn_ = 0;
  stackedRecords_ = {};
  drawCount_ = trajectoryDegree_ > 0 ? 0 : splats_.size();
  const vk::DeviceSize bytes = std::max<vk::DeviceSize>(splats_.size() * sizeof(shader::SplatRecord), 4);
  vertices_ = std::make_unique<gpu::Buffer>(
      context_, bytes, vk::BufferUsageFlagBits::eVertexBuffer | vk::BufferUsageFlagBits::eTransferDst,
      gpu::MemoryUsage::kDeviceLocal, "splat records");
  if (!splats_.empty()) {
    gpu::uploadBuffer(context_, submitter_, *vertices_, std::as_bytes(std::span(splats_)),
                      {vk::PipelineStageFlagBits2::eVertexAttributeInput, vk::AccessFlagBits2::eVertexAttributeRead});
  }
  if (trajectoryDegree_ > 0) {
    if (transition.size() != splats_.size())
      fail("a transition of ", splats_.size(), " splats with ", transition.size(), " destinations");
    transition_ = std::make_unique<gpu::Buffer>(
        context_, std::max<vk::DeviceSize>(transition.size() * sizeof(shader::TransitionRecord), 4),
        vk::BufferUsageFlagBits::eVertexBuffer | vk::BufferUsageFlagBits::eTransferDst, gpu::MemoryUsage::kDeviceLocal,
        "splat destinations");
    if (!transition.empty()) {
      gpu::uploadBuffer(context_, submitter_, *transition_, std::as_bytes(std::span(transition)),
                        {vk::PipelineStageFlagBits2::eVertexAttributeInput, vk::AccessFlagBits2::eVertexAttributeRead});
    }
    positionParameters_ = std::make_unique<gpu::Buffer>(
        context_, std::max<vk::DeviceSize>(vk::DeviceSize(levels) * sizeof(float), 4),
        vk::BufferUsageFlagBits::eStorageBuffer, gpu::MemoryUsage::kUpload, "splat position parameters");
    descriptors_.bindStorageBuffer(shader::kGeometryBindingTransition, positionParameters_->handle());
    // The classification's mask (MaskImage::update replaced the image).
    descriptors_.bindSampledImage(shader::kGeometryBindingHighlight, highlight_->image().view(),
                                  tableSampler_.handle());
  }
  if (stacked_) {
    stackCount_ = stacks.records.size();
    stackRecords_ =
        std::make_unique<gpu::Buffer>(context_, std::max<vk::DeviceSize>(stackCount_ * sizeof(shader::StackRecord), 4),
                                      vk::BufferUsageFlagBits::eVertexBuffer | vk::BufferUsageFlagBits::eTransferDst,
                                      gpu::MemoryUsage::kDeviceLocal, "splat stacks");
    if (stackCount_ > 0) {
      gpu::uploadBuffer(context_, submitter_, *stackRecords_, std::as_bytes(std::span(stacks.records)),
                        {vk::PipelineStageFlagBits2::eVertexAttributeInput, vk::AccessFlagBits2::eVertexAttributeRead});
    }
    stackMembers_ = std::make_unique<gpu::Buffer>(context_, std::max<vk::DeviceSize>(stackCount_ * sizeof(uint32_t), 4),
                                                  vk::BufferUsageFlagBits::eVertexBuffer, gpu::MemoryUsage::kUpload,
                                                  "splat stack members");
  }
  if (sorted_) {
    order_ =
        std::make_unique<gpu::Buffer>(context_, std::max<vk::DeviceSize>(splats_.size() * sizeof(uint32_t), 4),
                                      vk::BufferUsageFlagBits::eIndexBuffer, gpu::MemoryUsage::kUpload, "splat order");
  }
  buildSubset();
}

void SplatPass::setTransitionFrame(anim::RecordRange drawn, uint64_t atDestination,
                                   const std::vector<float>& positionParameters, const StackFrame& stacks) {
  if (trajectoryDegree_ == 0) fail("a transition frame for splats that do not move");
  if (drawn.first + drawn.count > splats_.size())
    fail("transition splats [", drawn.first, ", ", drawn.first + drawn.count, ") beyond the list of ", splats_.size());
  if (atDestination > drawn.count)
    fail(atDestination, " transition splats at their destinations of ", drawn.count, " drawn");
  if (positionParameters.size() * sizeof(float) > positionParameters_->size())
    fail(positionParameters.size(), " position parameters for a buffer of ", positionParameters_->size(), " bytes");
  const uint64_t stackedEnd = stacks.stacked.first + stacks.stacked.count;
  if (stacked_ &&
      (stacks.stacks > stackCount_ || stacks.members.size() != stacks.stacks ||
       (stacks.stacked.count > 0 && (stacks.stacked.first < drawn.first || stackedEnd > drawn.first + drawn.count)))) {
    fail(stacks.stacks, " stacks of ", stackCount_, " for records [", stacks.stacked.first, ", ", stackedEnd,
         ") of the drawn [", drawn.first, ", ", drawn.first + drawn.count, ")");
  }
  drawFirst_ = drawn.first;
  drawCount_ = drawn.count;
  atDestination_ = atDestination;
  if (stacked_) {
    stacksDrawn_ = stacks.stacks;
    stackedRecords_ = stacks.stacked.count > 0 ? stacks.stacked : anim::RecordRange{drawn.first, 0};
    if (!stacks.members.empty()) stackMembers_->write(std::span<const uint32_t>(stacks.members));
  }
  if (!positionParameters.empty()) positionParameters_->write(std::span<const float>(positionParameters));
}

void SplatPass::setBudget(std::optional<int> budget) {
  if (!subsetStage_ && !splatSubset(budget, splats_.size()).all())
    fail("splats.budget ", *budget, " of ", splats_.size(), " splats for a pass built without a budget");
  budget_ = budget;
  arrived_.invalidate();
  buildSubset();
}

void SplatPass::buildSubset() {
  subset_ = splatSubset(budget_, splats_.size());
  subsetRecords_ = subset_.all() ? SubsetRecords{} : subsetRecords(splats_, subset_);
  subsetIndices_.reset();
  const std::vector<uint32_t>& indices = subsetRecords_.indices;
  if (sorted_ || subset_.all()) return;
  subsetIndices_ =
      std::make_unique<gpu::Buffer>(context_, std::max<vk::DeviceSize>(indices.size() * sizeof(uint32_t), 4),
                                    vk::BufferUsageFlagBits::eIndexBuffer | vk::BufferUsageFlagBits::eTransferDst,
                                    gpu::MemoryUsage::kDeviceLocal, "splat subset");
  if (!indices.empty()) {
    gpu::uploadBuffer(context_, submitter_, *subsetIndices_, std::as_bytes(std::span(indices)),
                      {vk::PipelineStageFlagBits2::eIndexInput, vk::AccessFlagBits2::eIndexRead});
  }
}

std::size_t SplatPass::splatCount() const {
  if (subset_.all()) return drawCount_;
  const std::vector<uint32_t>& before = subsetRecords_.keptBefore;
  const auto kept = [&](uint64_t first, uint64_t count) { return before[first + count] - before[first]; };
  return kept(drawFirst_, drawCount_) - kept(stackedRecords_.first, stackedRecords_.count) + stackedRecords_.count;
}

void SplatPass::setFrame(const shader::GeometryParams& frameParams) {
  shader::GeometryParams params = frameParams;
  params.subsetExponent = float(subset_.exponent);
  params_.write(std::span<const shader::GeometryParams>(&params, 1));
  if (sorted_ && !splats_.empty()) {
    if (subset_.all()) {
      order_->write(std::span<const uint32_t>(backToFrontOrder(splatDepths(splats_, params, perspective_))));
    } else {
      std::vector<shader::SplatRecord> kept;
      for (uint32_t i : subsetRecords_.indices) kept.push_back(splats_[i]);
      std::vector<uint32_t> order = backToFrontOrder(splatDepths(kept, params, perspective_));
      for (uint32_t& i : order) i = subsetRecords_.indices[i];
      order_->write(std::span<const uint32_t>(order));
    }
  }
  arrivedPlan_ = reuseArrived_ ? arrived_.plan(params, drawFirst_, atDestination_) : ArrivedPlan{};
  if (arrivedPlan_.use && !arrivedLayer_)
    arrivedLayer_ = std::make_unique<GeometryLayer>(context_, target_.layer->size(), target_.layer->oit());
}

std::vector<ImageUse> SplatPass::uses() const {
  if (!arrivedPlan_.use) return target_.uses();
  // The frame's layer is copied into, then drawn into.
  const gpu::Access copyThenDraw{vk::PipelineStageFlagBits2::eCopy | vk::PipelineStageFlagBits2::eColorAttachmentOutput,
                                 vk::AccessFlagBits2::eTransferWrite | vk::AccessFlagBits2::eColorAttachmentRead |
                                     vk::AccessFlagBits2::eColorAttachmentWrite};
  std::vector<ImageUse> uses;
  for (const gpu::Image* image : target_.layer->images()) uses.push_back({image, copyThenDraw, true, true});
  return uses;
}

void SplatPass::drawRecords(const vk::raii::CommandBuffer& cmd, uint64_t first, uint64_t count) const {
  const std::array<vk::Buffer, 2> vertices = {vertices_->handle(),
                                              transition_ ? transition_->handle() : vk::Buffer(nullptr)};
  // A subset draws its own records of [first, first + count): a range of its index list
  // (sorted: the whole list, whose order holds only the subset's records).
  if (!subset_.all()) {
    const std::vector<uint32_t>& before = subsetRecords_.keptBefore;
    const uint64_t end = before[first + count];
    first = before[first];
    count = end - first;
  }
  const vk::Buffer indices =
      sorted_ ? order_->handle() : (subsetIndices_ ? subsetIndices_->handle() : vk::Buffer(nullptr));
  gpu::draw(cmd, pipeline_, descriptors_.handle(),
            {.extent = target_.extent(),
             .vertexBuffers = std::span(vertices.data(), trajectoryDegree_ > 0 ? 2 : 1),
             .indexBuffer = indices,
             .count = uint32_t(count),
             .first = uint32_t(first)});
}

void SplatPass::drawStacks(const vk::raii::CommandBuffer& cmd) const {
  const std::array<vk::Buffer, 2> vertices = {stackRecords_->handle(), stackMembers_->handle()};
  gpu::draw(cmd, *stackPipeline_, descriptors_.handle(),
            {.extent = target_.extent(), .vertexBuffers = vertices, .count = uint32_t(stacksDrawn_)});
}

void SplatPass::record(const vk::raii::CommandBuffer& cmd) const {
  if (arrivedPlan_.use) {
    recordWithArrived(cmd);
    return;
  }
  const std::vector<gpu::RenderTarget> targets = target_.renderTargets();
  const gpu::RenderingScope rendering(cmd, target_.extent(), targets);
  if (!stacked_) {
    drawRecords(cmd, drawFirst_, drawCount_);
    return;
  }
  // The stacks in the list's order, in place of the records they stand for (the drawn
  // range's start forward, its end in reverse).
  const uint64_t stackedEnd = stackedRecords_.first + stackedRecords_.count;
  drawRecords(cmd, drawFirst_, stackedRecords_.first - drawFirst_);
  if (stacksDrawn_ > 0) drawStacks(cmd);
  drawRecords(cmd, stackedEnd, drawFirst_ + drawCount_ - stackedEnd);
}

void SplatPass::recordWithArrived(const vk::raii::CommandBuffer& cmd) const {
  const gpu::Access attachment{vk::PipelineStageFlagBits2::eColorAttachmentOutput,
                               vk::AccessFlagBits2::eColorAttachmentRead | vk::AccessFlagBits2::eColorAttachmentWrite};
  const gpu::Access copyRead{vk::PipelineStageFlagBits2::eCopy, vk::AccessFlagBits2::eTransferRead};
  const gpu::Access copyWrite{vk::PipelineStageFlagBits2::eCopy, vk::AccessFlagBits2::eTransferWrite};
  const std::vector<const gpu::Image*> kept = arrivedLayer_->images();
  const std::vector<const gpu::Image*> layer = target_.layer->images();
  // The newly arrived into the kept image, after the last frame's copy out of it (which left
  // it a copy source).
  std::vector<gpu::RenderTarget> keptTargets;
  for (const gpu::Image* image : kept) {
    gpu::imageBarrier(cmd, image->handle(),
                      arrivedPlan_.clear ? vk::ImageLayout::eUndefined : vk::ImageLayout::eTransferSrcOptimal,
                      vk::ImageLayout::eGeneral, copyRead, attachment);
  }
  // As GeometryTarget::renderTargets clears the frame's layer (the revealage starts at 1).
  for (std::size_t i = 0; i < kept.size(); ++i) {
    keptTargets.push_back({.view = kept[i]->view(),
                           .clear = arrivedPlan_.clear,
                           .clearValue = i == 2 ? std::array<float, 4>{1, 1, 1, 1} : std::array<float, 4>{}});
  }
  if (arrivedPlan_.end > arrivedPlan_.drawFrom || arrivedPlan_.clear) {
    const gpu::RenderingScope rendering(cmd, target_.extent(), keptTargets);
    drawRecords(cmd, arrivedPlan_.drawFrom, arrivedPlan_.end - arrivedPlan_.drawFrom);
  }
  // Copied into the frame's layer, the splats in flight over it.
  const glm::ivec2 size = target_.layer->size();
  const vk::ImageCopy region{.srcSubresource = {vk::ImageAspectFlagBits::eColor, 0, 0, 1},
                             .dstSubresource = {vk::ImageAspectFlagBits::eColor, 0, 0, 1},
                             .extent = {uint32_t(size.x), uint32_t(size.y), 1}};
  // The frame's layer is in GENERAL between passes (render/image_hazards.hpp): it returns there.
  for (std::size_t i = 0; i < kept.size(); ++i) {
    gpu::imageBarrier(cmd, kept[i]->handle(), vk::ImageLayout::eGeneral, vk::ImageLayout::eTransferSrcOptimal,
                      attachment, copyRead);
    gpu::imageBarrier(cmd, layer[i]->handle(), vk::ImageLayout::eUndefined, vk::ImageLayout::eTransferDstOptimal,
                      copyWrite, copyWrite);
    cmd.copyImage(kept[i]->handle(), vk::ImageLayout::eTransferSrcOptimal, layer[i]->handle(),
                  vk::ImageLayout::eTransferDstOptimal, region);
    gpu::imageBarrier(cmd, layer[i]->handle(), vk::ImageLayout::eTransferDstOptimal, vk::ImageLayout::eGeneral,
                      copyWrite, attachment);
  }
  std::vector<gpu::RenderTarget> targets = target_.renderTargets();
  for (gpu::RenderTarget& target : targets) target.clear = false;
  const gpu::RenderingScope rendering(cmd, target_.extent(), targets);
  drawRecords(cmd, arrivedPlan_.end, drawFirst_ + drawCount_ - arrivedPlan_.end);
}

}  // namespace voltra::render
