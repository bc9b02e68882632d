#include "render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/stopwatch.hpp"
#include "scene/ray_geometry.hpp"
#include "volume/brick_size.hpp"

namespace voltra::render {
namespace {

// Sample indices are floats in the shader: exact up to 2^24 per ray.
constexpr double kMaxSamplesPerRay = 16777216.0;
constexpr std::size_t kSparePasses = 3;
// The most device memory a corner atlas may take (all bricks resident).
constexpr std::size_t kCornerAtlasBudget = std::size_t(1) << 30;
// A whole-volume slot keeps the transparent bricks too: "auto" takes one where it holds
// at most this many times the texels of the resident bricks' slots, or kWholeVolumeFreeTexels.
constexpr double kWholeVolumeMemoryFactor = 2.0;
constexpr double kWholeVolumeFreeTexels = double(1 << 25);

gpu::ImageDesc targetDesc(const Scene& scene, const char* name) {
  return {.type = vk::ImageType::e2D,
          .format = vk::Format::eR32G32B32A32Sfloat,
          .extent = {uint32_t(scene.image.width), uint32_t(scene.image.height), 1},
          .usage = vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferSrc |
                   vk::ImageUsageFlagBits::eTransferDst,
          .name = name};
}

vk::DeviceSize targetBytes(const Scene& scene) { return vk::DeviceSize(scene.image.width) * scene.image.height * 16; }

SkipRule skipRuleFor(BlendMode mode) {
  switch (mode) {
    case BlendMode::kComposite: return SkipRule::kTransparent;
    case BlendMode::kMip: return SkipRule::kTransparentBelowMax;
    case BlendMode::kMinip: return SkipRule::kTransparentAboveMin;
    case BlendMode::kAverage: return SkipRule::kNever;
    case BlendMode::kAdditive: return SkipRule::kZero;
    case BlendMode::kIsosurface: return SkipRule::kIsoRange;
  }
  return SkipRule::kNever;
}

void validateStep(double step, const Volume& volume) {
  if (!(step > 0.0) || !std::isfinite(step)) fail("step ", step, " must be a positive number of voxels");
  const double diagonal = glm::length(glm::dvec3(volume.dims()));
  if (diagonal / step > kMaxSamplesPerRay) {
    fail("step ", step, " would take ", std::llround(diagonal / step),
         " samples along the volume's diagonal; at most 2^24 per ray (float sample index)");
  }
}

void validateScene(const Scene& scene, const Volume& volume) {
  if (scene.classification != Classification::kPost && scene.mode != BlendMode::kComposite) {
    fail("classification \"", classificationName(scene.classification), "\" applies to mode composite only (mode is ",
         blendModeName(scene.mode), ")");
  }
  validateStep(scene.step, volume);
  if (scene.tile.x * scene.tile.y > 1024) fail("tile ", scene.tile.x, "x", scene.tile.y, " exceeds 1024 invocations");
}

// Pre-integration reads samples a step away from the cell: widen the ranges by a step.
int cellMargin(const Scene& scene) {
  return scene.classification == Classification::kPreintegrated ? 1 + int(std::ceil(scene.step)) : 1;
}

// Where a ray that crosses no resident brick ends exactly like one that misses the volume
// (no samples, no colour, infinite depth), tiles are planned by resident bricks; average,
// additive and isosurface rays produce a result from skipped bricks too (a mean, the
// table's colour at 0, a crossing at a brick face), so they use the volume's box.
bool tilesByBricks(const RaycastVariant& variant) {
  return variant.skipping && (variant.mode == shader::kModeComposite || variant.mode == shader::kModeMip ||
                              variant.mode == shader::kModeMinip);
}

const gpu::Access kClearWrite{vk::PipelineStageFlagBits2::eClear, vk::AccessFlagBits2::eTransferWrite};

}  // namespace

void Renderer::planTiles(const BrickPlan& plan, const RaycastVariant& variant) {
  if (tilesByBricks(variant)) {
    contributingBoxes_ = residentBrickBoxes(bricks_, plan, variant.mode == shader::kModeComposite);
  } else {
    contributingBoxes_ = {IndexBox{glm::dvec3(0.0), glm::dvec3(volume_.dims())}};
  }
}

void Renderer::bakeTables() {
  if (scene_.classification == Classification::kPreintegrated) {
    lut_ = bakeTransferLut(scene_.transferFunction, scene_.lutSize, 1.0);
    preintegration_ = bakePreintegrationTable(lut_, scene_.preintegrationSize, scene_.step);
  } else {
    lut_ = bakeTransferLut(scene_.transferFunction, scene_.lutSize, lutStepRatio(scene_));
  }
  ramps_ = exactTransfer(scene_);
  if (ramps_) boundOpacityForSkipping(lut_, scene_.transferFunction);
}

namespace {

// Windowed value v in [0, 1] -> texture coordinate of entry v (size - 1) of a table.
glm::dvec2 tableCoordinates(int size) { return {double(size - 1) / size, 0.5 / size}; }

}  // namespace

Renderer::Renderer(gpu::Context& context, const Scene& scene, const Volume& volume)
    : context_(context),
      scene_(scene),
      volume_(volume),
      submitter_(context),
      window_(makeWindowMap(volume, scene.window->x, scene.window->y)),
      linearSampler_(context, vk::Filter::eLinear, "linear sampler"),
      color_(context, targetDesc(scene, "colour target")),
      rayInfo_(context, targetDesc(scene, "ray info target")),
      colorReadback_(context, targetBytes(scene), vk::BufferUsageFlagBits::eTransferDst, gpu::MemoryUsage::kReadback,
                     "colour readback"),
      rayInfoReadback_(context, targetBytes(scene), vk::BufferUsageFlagBits::eTransferDst, gpu::MemoryUsage::kReadback,
                       "ray info readback"),
      timer_(context, 1) {
  validateScene(scene_, volume_);
  Stopwatch upload;
  bakeTables();
  const RaycastVariant variant = raycastVariant(scene_, ramps());
  const int apron =
      scene_.gradient == GradientMethod::kOnTheFly && (scene_.shading.enabled || scene_.gradientOpacity > 0) ? 2 : 1;
  cells_ = computeCellRanges(volume_, std::min(8, scene_.brickSize.value_or(32)), cellMargin(scene_));
  std::optional<BrickPlan> planned;  // the choice's plan of 32^3 bricks, when that is the size chosen
  if (!scene_.brickSize) scene_.brickSize = autoBrickSize(variant, apron, planned);
  bricks_ = makeBrickLayout(volume_.dims(), *scene_.brickSize, apron);
  const BrickPlan plan = planned ? refineBoxes(std::move(*planned)) : makePlan(variant.skipping);
  bricks_.wholeVolume =
      chooseWholeVolumeSlot(variant, apron, double(plan.residentCount) * std::pow(double(bricks_.slotSize()), 3.0));
  scene_.atlasSlots = bricks_.wholeVolume ? AtlasSlots::kWholeVolume : AtlasSlots::kPerBrick;
  planTiles(plan, variant);

  // The atlases this variant reads: value (+gradient when stored), or pre-classified
  // colour plus a value(+gradient) atlas when shading needs a gradient.
  const bool storedGradient = variant.gradientSource == shader::kGradientStored;
  const bool corners = chooseCornerAtlas(variant);
  scene_.valueAtlas = corners ? ValueAtlas::kCorners : ValueAtlas::kVoxels;
  const AtlasEncoding valueAtlas = corners ? *cornerEncoding(volume_.type()) : valueEncoding(volume_.type(), storedGradient);
  if (variant.classification == shader::kClassificationPre) {
    stats_.encodings.push_back(AtlasEncoding::kClassified16);
    if (variant.gradientSource != shader::kGradientNone) stats_.encodings.push_back(valueAtlas);
  } else {
    stats_.encodings.push_back(valueAtlas);
  }
  // Rays never read past a slot's apron, so the border is never sampled. With clamp-to-edge
  // lavapipe filters an 8-bit atlas with 8-bit weights (up to 9/255 off in a composite);
  // clamp-to-border keeps it on its float path, as for R16, at 2-3% of the frame (measured
  // on the bench workload), so only R8 atlases get it.
  const bool eightBit = std::find(stats_.encodings.begin(), stats_.encodings.end(), AtlasEncoding::kValue8) !=
                        stats_.encodings.end();
  volumeSampler_.emplace(context_, scene_.interpolation == Interpolation::kNearest ? vk::Filter::eNearest : vk::Filter::eLinear,
                         "volume sampler",
                         eightBit ? vk::SamplerAddressMode::eClampToBorder : vk::SamplerAddressMode::eClampToEdge);
  const Preclassification classification{&lut_, window_};
  deviceVolume_ = std::make_unique<DeviceVolume>(context_, submitter_, volume_, bricks_, stats_.encodings, plan, classification);
  transferTable_ = std::make_unique<TransferTable>(context_, submitter_, lut_);
  preintegrationTable_ = preintegration_ ? std::make_unique<TransferTable>(context_, submitter_, *preintegration_)
                                         : TransferTable::placeholder2D(context_, submitter_);
  stats_.uploadMs = upload.elapsedMs();
  stats_.bricksTotal = bricks_.brickCount();
  stats_.bricksResident = deviceVolume_->residentCount();
  stats_.deviceBytes = deviceVolume_->deviceBytes();

  useRaycastPass(currentVariant());  // now with the brick size and the atlas chosen
  log::info("bricks: ", stats_.bricksResident, " of ", stats_.bricksTotal, " resident; device memory ",
            stats_.deviceBytes >> 20, " MiB; upload ", stats_.uploadMs, " ms; pipeline warm-up ", stats_.warmUpMs, " ms");
}

void Renderer::useRaycastPass(const RaycastVariant& variant) {
  if (raycast_ && raycast_->variant() == variant) {
    raycast_->bindVolume(*deviceVolume_);
    return;
  }
  if (raycast_) sparePasses_.push_back(std::move(raycast_));
  const auto spare = std::find_if(sparePasses_.begin(), sparePasses_.end(),
                                  [&](const auto& pass) { return pass->variant() == variant; });
  if (spare != sparePasses_.end()) {
    raycast_ = std::move(*spare);
    sparePasses_.erase(spare);
    raycast_->bindVolume(*deviceVolume_);
    return;
  }
  if (sparePasses_.size() > kSparePasses) sparePasses_.erase(sparePasses_.begin());
  Stopwatch warmUp;
  raycast_ = std::make_unique<RaycastPass>(context_, variant,
                                           RaycastInputs{.volume = deviceVolume_.get(),
                                                         .transfer = transferTable_.get(),
                                                         .preintegration = preintegrationTable_.get(),
                                                         .volumeSampler = &*volumeSampler_,
                                                         .lutSampler = &linearSampler_,
                                                         .color = &color_,
                                                         .rayInfo = &rayInfo_});
  raycast_->warmUp(submitter_);
  stats_.warmUpMs = warmUp.elapsedMs();
}

// Composite rays clip to occupancy boxes, whose cost the model of brick_size.hpp predicts
// (measured on composite scenes only). MIP and MinIP skip bricks by the ray's running
// extreme, which favours small bricks in a way no static count captures; average, additive
// and isosurface rays were not measured against brick sizes. They all keep 32^3.
// With a whole-volume slot no ray crosses a brick in its march, and the smallest bricks
// give the tightest first and last occupied runs: 32^3.
int Renderer::autoBrickSize(const RaycastVariant& variant, int apron, std::optional<BrickPlan>& plan) const {
  if (variant.mode != shader::kModeComposite) return 32;
  Stopwatch time;
  BrickSizeChoice choice = chooseBrickSize(volume_.dims(), apron, cells_, skipCriteria(), variant.skipping, scene_.step);
  if (chooseWholeVolumeSlot(variant, apron, choice.candidates.front().residentTexels)) {
    choice.brickSize = choice.candidates.front().brickSize;
    log::info("brick size ", choice.brickSize, " (auto: a whole-volume slot)");
  }
  if (choice.brickSize == choice.candidates.front().brickSize) plan = std::move(choice.smallestPlan);
  for (const auto& c : choice.candidates) {
    log::debug("brick size ", c.brickSize, ": samples ", c.sampleVolume / scene_.step, ", crossings ", c.crossingArea,
               ", cost ", c.cost, c.withinMemory ? "" : " (over the memory limit)");
  }
  log::info("brick size ", choice.brickSize, " (auto, chosen in ", time.elapsedMs(), " ms)");
  return choice.brickSize;
}

double Renderer::voxelAtlasTexelBytes(const RaycastVariant& variant) const {
  const double value = double(texelBytes(valueEncoding(volume_.type(), variant.gradientSource == shader::kGradientStored)));
  return variant.classification == shader::kClassificationPre ? std::max(value, double(texelBytes(AtlasEncoding::kClassified16)))
                                                              : value;
}

std::string Renderer::wholeVolumeObstacle(const RaycastVariant& variant, int apron) const {
  if (variant.mode != shader::kModeComposite) return "it serves mode composite only";
  const glm::dvec3 extent(glm::dvec3(volume_.dims()) + 2.0 * apron);
  const double largestSide = std::max({extent.x, extent.y, extent.z});
  if (largestSide > double(context_.limits().maxImageDimension3D)) {
    return concat("its side of ", largestSide, " texels exceeds maxImageDimension3D=", context_.limits().maxImageDimension3D);
  }
  const double bytes = extent.x * extent.y * extent.z * voxelAtlasTexelBytes(variant);
  if (bytes > double(context_.limits().maxMemoryAllocationSize)) {
    return concat("it would take ", std::llround(bytes / (1 << 20)), " MiB, more than the ",
                  context_.limits().maxMemoryAllocationSize >> 20, " MiB the device allocates at once");
  }
  return {};
}

bool Renderer::chooseWholeVolumeSlot(const RaycastVariant& variant, int apron, double residentTexels) const {
  if (scene_.atlasSlots == AtlasSlots::kPerBrick) return false;
  const std::string obstacle = wholeVolumeObstacle(variant, apron);
  if (scene_.atlasSlots == AtlasSlots::kWholeVolume) {
    if (!obstacle.empty()) fail("atlas_slots \"whole_volume\" does not apply to this scene: ", obstacle);
    return true;
  }
  const glm::dvec3 extent(glm::dvec3(volume_.dims()) + 2.0 * apron);
  const double texels = extent.x * extent.y * extent.z;
  return obstacle.empty() && texels <= std::max(kWholeVolumeMemoryFactor * residentTexels, kWholeVolumeFreeTexels);
}

void Renderer::setTransferFunction(const TransferFunction& function) {
  Scene next = scene_;
  next.transferFunction = function;
  exactTransfer(next);  // throws, before anything changes, where "exact" is not possible
  scene_.transferFunction = function;
  bakeTables();
  reclassify();
}

void Renderer::setStep(double step) {
  validateStep(step, volume_);
  Scene next = scene_;
  next.step = step;
  exactTransfer(next);
  const int margin = cellMargin(scene_);
  scene_.step = step;
  bakeTables();
  if (cellMargin(scene_) != margin) cells_ = computeCellRanges(volume_, cells_.cellSize, cellMargin(scene_));
  reclassify();
}

void Renderer::setWindow(glm::dvec2 window) {
  window_ = makeWindowMap(volume_, window.x, window.y);
  scene_.window = window;
  reclassify();
}

RaycastVariant Renderer::currentVariant() const {
  RaycastVariant variant = raycastVariant(scene_, ramps());
  if (scene_.valueAtlas == ValueAtlas::kCorners) variant.cornerBits = cornerBits(*cornerEncoding(volume_.type()));
  variant.wholeVolumeAtlas = bricks_.wholeVolume;
  return variant;
}

std::string Renderer::cornerAtlasObstacle(const RaycastVariant& variant) const {
  // Corners serve trilinear values: gradients on the fly from more of them, stored ones not
  // at all, and pre-classification interpolates colours.
  if (!cornerEncoding(volume_.type())) {
    return "it holds uint8, uint16 and int16 volumes only (the volume is " + std::string(voxelTypeName(volume_.type())) + ")";
  }
  if (scene_.interpolation != Interpolation::kTrilinear) return "it serves trilinear interpolation only";
  if (variant.gradientSource == shader::kGradientStored) {
    return "shading and gradient opacity with stored gradients need them in the atlas (gradient \"on_the_fly\" reads corners)";
  }
  if (variant.classification == shader::kClassificationPre) return "pre-classification interpolates colours, not values";
  return {};
}

bool Renderer::chooseCornerAtlas(const RaycastVariant& variant) const {
  if (scene_.valueAtlas == ValueAtlas::kVoxels) return false;
  const std::string obstacle = cornerAtlasObstacle(variant);
  // Eight times the memory of the voxel atlas, counted with every brick resident, so that
  // no later transfer function outgrows it.
  const glm::dvec3 slot(bricks_.slotExtent());
  const double texel = double(texelBytes(cornerEncoding(volume_.type()).value_or(AtlasEncoding::kCorners8)));
  const double bytes = double(bricks_.slotCount()) * slot.x * slot.y * slot.z * texel;
  const double largest = double(context_.limits().maxMemoryAllocationSize);
  if (scene_.valueAtlas == ValueAtlas::kCorners) {
    if (!obstacle.empty()) fail("value_atlas \"corners\" does not apply to this scene: ", obstacle);
    if (bytes > largest) {
      fail("value_atlas \"corners\" would take ", std::llround(bytes / (1 << 20)), " MiB with every brick resident, more than the ",
           std::llround(largest / (1 << 20)), " MiB the device allocates at once; use \"voxels\"");
    }
    return true;
  }
  return obstacle.empty() && bytes <= std::min(double(kCornerAtlasBudget), largest);
}

void Renderer::reclassify() {
  Stopwatch time;
  const BrickPlan plan = makePlan(raycast_->variant().skipping);
  planTiles(plan, raycast_->variant());
  deviceVolume_->update(plan, Preclassification{&lut_, window_},
                        raycast_->variant().classification == shader::kClassificationPre);
  transferTable_->update(lut_);
  if (preintegration_) preintegrationTable_->update(*preintegration_);
  useRaycastPass(currentVariant());
  stats_.bricksResident = deviceVolume_->residentCount();
  stats_.deviceBytes = deviceVolume_->deviceBytes();
  log::info("reclassified in ", time.elapsedMs(), " ms: ", stats_.bricksResident, " of ", stats_.bricksTotal,
            " bricks resident");
}

BrickPlan Renderer::makePlan(bool skipping) const {
  return refineBoxes(planBricks(bricks_, cells_, skipCriteria(), skipping));
}

BrickPlan Renderer::refineBoxes(BrickPlan plan) const {
  Stopwatch time;
  tightenOccupancyBoxes(volume_, bricks_, cells_, skipCriteria(), plan);
  log::debug("occupancy boxes tightened to dual cells in ", time.elapsedMs(), " ms");
  return plan;
}

SkipCriteria Renderer::skipCriteria() const {
  return {.rule = preintegration_ ? SkipRule::kPreintegrated : skipRuleFor(scene_.mode),
          .lut = &lut_,
          .preintegration = preintegration_ ? &*preintegration_ : nullptr,
          .window = window_,
          .iso = scene_.iso};
}

Frame Renderer::render(const CameraSettings& camera) {
  const RayGeometry geometry = makeRayGeometry(scene_, volume_, camera);
  const AtlasEncoding gradientSource = stats_.encodings.back();
  const glm::ivec2 size(scene_.image.width, scene_.image.height);
  const TileSet tiles = visibleTiles(geometry, size, raycast_->variant().tile, contributingBoxes_);
  raycast_->setFrame(makeRaycastParams({.scene = &scene_,
                                        .geometry = &geometry,
                                        .bricks = &deviceVolume_->brickLayout(),
                                        .atlas = &deviceVolume_->atlasLayout(),
                                        .window = window_,
                                        .gradientDecode = gradientDecode(gradientSource),
                                        .lutCoordinates = tableCoordinates(lut_.size),
                                        .preintegrationCoordinates =
                                            tableCoordinates(preintegration_ ? preintegration_->size : 1),
                                        .ramps = ramps()}),
                     tiles);
  timer_.reset();
  submitter_.submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
    // Whatever the last frame (or the warm-up) left is discarded, after its writes and
    // read-back copies are done.
    const gpu::Access lastUse{vk::PipelineStageFlagBits2::eComputeShader | vk::PipelineStageFlagBits2::eCopy,
                              vk::AccessFlagBits2::eShaderWrite};
    const gpu::Access firstUse{vk::PipelineStageFlagBits2::eComputeShader | vk::PipelineStageFlagBits2::eClear,
                               vk::AccessFlagBits2::eShaderWrite | vk::AccessFlagBits2::eTransferWrite};
    for (const gpu::Image* image : {&color_, &rayInfo_}) {
      gpu::imageBarrier(cmd, image->handle(), vk::ImageLayout::eUndefined, vk::ImageLayout::eGeneral, lastUse, firstUse);
    }
    timer_.begin(cmd, 0);
    if (!tiles.complete()) {
      // What the raycaster writes for a ray that misses: the background, premultiplied;
      // infinite depth, no samples.
      const glm::vec4 background(scene_.image.background);
      const vk::ClearColorValue missColor(std::array<float, 4>{background.r * background.a, background.g * background.a,
                                                               background.b * background.a, background.a});
      const vk::ClearColorValue missInfo(std::array<float, 4>{std::numeric_limits<float>::infinity(), 0.0f, 0.0f, 0.0f});
      cmd.clearColorImage(color_.handle(), vk::ImageLayout::eGeneral, missColor, gpu::Image::wholeColorRange());
      cmd.clearColorImage(rayInfo_.handle(), vk::ImageLayout::eGeneral, missInfo, gpu::Image::wholeColorRange());
      for (const gpu::Image* image : {&color_, &rayInfo_}) {
        gpu::imageBarrier(cmd, image->handle(), vk::ImageLayout::eGeneral, vk::ImageLayout::eGeneral, kClearWrite,
                          gpu::access::kComputeWrite);
      }
    }
    raycast_->record(cmd);
    timer_.end(cmd, 0);
    const vk::BufferImageCopy copy{.imageSubresource = {.aspectMask = vk::ImageAspectFlagBits::eColor, .layerCount = 1},
                                   .imageExtent = {uint32_t(size.x), uint32_t(size.y), 1}};
    for (auto [image, buffer] : {std::pair{&color_, &colorReadback_}, std::pair{&rayInfo_, &rayInfoReadback_}}) {
      gpu::imageBarrier(cmd, image->handle(), vk::ImageLayout::eGeneral, vk::ImageLayout::eTransferSrcOptimal,
                        gpu::access::kComputeWrite, gpu::access::kTransferRead);
      cmd.copyImageToBuffer(image->handle(), vk::ImageLayout::eTransferSrcOptimal, buffer->handle(), copy);
      gpu::bufferBarrier(cmd, buffer->handle(), gpu::access::kTransferWrite, gpu::access::kHostRead);
    }
  });

  Frame frame;
  frame.width = size.x;
  frame.height = size.y;
  frame.gpuMs = timer_.milliseconds(0);
  frame.tilesRun = tiles.tiles.size();
  frame.tilesTotal = tiles.total();
  const std::size_t floats = std::size_t(size.x) * size.y * 4;
  frame.rgba.resize(floats);
  frame.rayInfo.resize(floats);
  std::memcpy(frame.rgba.data(), colorReadback_.mapped().data(), floats * sizeof(float));
  std::memcpy(frame.rayInfo.data(), rayInfoReadback_.mapped().data(), floats * sizeof(float));
  double samples = 0.0;
  for (std::size_t i = 1; i < floats; i += 4) samples += frame.rayInfo[i];
  frame.samples = uint64_t(samples);
  return frame;
}

}  // namespace voltra::render
