#include "plan/scene_plan.hpp"

#include "plan/transition_plan.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/stopwatch.hpp"
#include "volume/brick_size.hpp"
#include "volume/empty_space.hpp"

namespace voltra {
namespace {

// Sample indices are floats in the shader: exact up to 2^24 per ray.
constexpr double kMaxSamplesPerRay = 16777216.0;
// The most device memory a corner atlas may take (all bricks resident).
constexpr double kCornerAtlasBudget = double(std::size_t(1) << 30);
// A whole-volume slot keeps the transparent bricks too: "auto" takes one where it holds
// at most this many times the texels of the resident bricks' slots, or kWholeVolumeFreeTexels.
constexpr double kWholeVolumeMemoryFactor = 2.0;
constexpr double kWholeVolumeFreeTexels = double(1 << 25);

// On-the-fly gradients difference samples a voxel away from the sample: two apron voxels.
int apronFor(const RaycastVariant& variant) { return variant.gradientSource == shader::kGradientOnTheFly ? 2 : 1; }

glm::dvec3 wholeVolumeExtent(const Volume& volume, int apron) { return glm::dvec3(volume.dims()) + 2.0 * apron; }

double volumeOf(glm::dvec3 extent) { return extent.x * extent.y * extent.z; }

// Bytes per texel of the atlases a voxel (not corner) value atlas needs.
double voxelAtlasTexelBytes(const Volume& volume, const RaycastVariant& variant) {
  const double value =
      double(texelBytes(valueEncoding(volume.type(), variant.gradientSource == shader::kGradientStored)));
  return variant.classification == shader::kClassificationPre
             ? std::max(value, double(texelBytes(AtlasEncoding::kClassified16)))
             : value;
}

// Why one atlas slot cannot hold the whole volume for this scene (empty: it can).
std::string wholeVolumeObstacle(const PlanInputs& in, const RaycastVariant& variant, int apron) {
  if (variant.mode != shader::kModeComposite) return "it serves mode composite only";
  const glm::dvec3 extent = wholeVolumeExtent(in.volume, apron);
  const double largestSide = std::max({extent.x, extent.y, extent.z});
  if (largestSide > double(in.limits.maxImageDimension3D)) {
    return concat("its side of ", largestSide, " texels exceeds maxImageDimension3D=", in.limits.maxImageDimension3D);
  }
  const double bytes = volumeOf(extent) * voxelAtlasTexelBytes(in.volume, variant);
  if (bytes > double(in.limits.maxMemoryAllocationSize)) {
    return concat("it would take ", std::llround(bytes / (1 << 20)), " MiB, more than the ",
                  in.limits.maxMemoryAllocationSize >> 20, " MiB the device allocates at once");
  }
  return {};
}

// Whether one slot holds the whole volume, given the texels of the resident bricks' own
// slots in the layout it would replace (computed only when the answer depends on them).
template <typename ResidentTexels>
bool chooseWholeVolumeSlot(const PlanInputs& in, const RaycastVariant& variant, int apron,
                           ResidentTexels residentTexels) {
  if (in.scene.atlasSlots == AtlasSlots::kPerBrick) return false;
  const std::string obstacle = wholeVolumeObstacle(in, variant, apron);
  if (in.scene.atlasSlots == AtlasSlots::kWholeVolume) {
    if (!obstacle.empty()) fail("atlas_slots \"whole_volume\" does not apply to this scene: ", obstacle);
    return true;
  }
  if (!obstacle.empty()) return false;
  const double texels = volumeOf(wholeVolumeExtent(in.volume, apron));
  return texels <= kWholeVolumeFreeTexels || texels <= kWholeVolumeMemoryFactor * residentTexels();
}

// Composite rays clip to occupancy boxes, whose cost the model of brick_size.hpp predicts
// (measured on composite scenes only). MIP and MinIP skip bricks by the ray's running
// extreme, which favours small bricks in a way no static count captures; average, additive
// and isosurface rays were not measured against brick sizes. They all keep 32^3.
// With a whole-volume slot no ray crosses a brick in its march, and the smallest bricks
// give the tightest first and last occupied runs: 32^3.
int autoBrickSize(const PlanInputs& in, const RaycastVariant& variant, int apron) {
  if (variant.mode != shader::kModeComposite) return 32;
  Stopwatch time;
  const BrickSizeChoice choice = chooseBrickSize(in.volume.dims(), apron, in.cells, skipCriteria(in.scene, in.tables),
                                                 variant.skipping, in.scene.step);
  const BrickSizeEstimate& smallest = choice.candidates.front();
  if (chooseWholeVolumeSlot(in, variant, apron, [&] { return smallest.residentTexels; })) {
    log::info("brick size ", smallest.brickSize, " (auto: a whole-volume slot)");
    return smallest.brickSize;
  }
  for (const auto& c : choice.candidates) {
    log::debug("brick size ", c.brickSize, ": samples ", c.sampleVolume / in.scene.step, ", crossings ", c.crossingArea,
               ", cost ", c.cost, c.withinMemory ? "" : " (over the memory limit)");
  }
  log::info("brick size ", choice.brickSize, " (auto, chosen in ", time.elapsedMs(), " ms)");
  return choice.brickSize;
}

// Why a corner atlas cannot serve this scene (empty: it can). Corners serve trilinear
// values: gradients on the fly from more of them, stored ones not at all, and
// pre-classification interpolates colours.
std::string cornerAtlasObstacle(const PlanInputs& in, const RaycastVariant& variant) {
  if (!cornerEncoding(in.volume.type())) {
    return concat("it holds uint8, uint16 and int16 volumes only (the volume is ", voxelTypeName(in.volume.type()),
                  ")");
  }
  if (in.scene.interpolation != Interpolation::kTrilinear) return "it serves trilinear interpolation only";
  if (variant.gradientSource == shader::kGradientStored) {
    return "shading and gradient opacity with stored gradients need them in the atlas (gradient \"on_the_fly\" reads "
           "corners)";
  }
  if (variant.classification == shader::kClassificationPre)
    return "pre-classification interpolates colours, not values";
  return {};
}

// Eight times the memory of the voxel atlas, counted with every brick resident, so that no
// later transfer function outgrows it. A one-frame render gains less from the corner atlas
// than its eightfold upload costs (docs/rendering.md, "Corner atlas"), so it takes voxels.
ValueAtlas chooseValueAtlas(const PlanInputs& in, const RaycastVariant& variant, const BrickLayout& bricks) {
  if (in.scene.valueAtlas == ValueAtlas::kVoxels) return ValueAtlas::kVoxels;
  const std::string obstacle = cornerAtlasObstacle(in, variant);
  const glm::dvec3 slot(bricks.slotExtent());
  const double texel = double(texelBytes(cornerEncoding(in.volume.type()).value_or(AtlasEncoding::kCorners8)));
  const double bytes = double(bricks.slotCount()) * volumeOf(slot) * texel;
  const double largest = double(in.limits.maxMemoryAllocationSize);
  if (in.scene.valueAtlas == ValueAtlas::kCorners) {
    if (!obstacle.empty()) fail("value_atlas \"corners\" does not apply to this scene: ", obstacle);
    if (bytes > largest) {
      fail("value_atlas \"corners\" would take ", std::llround(bytes / (1 << 20)),
           " MiB with every brick resident, more than the ", std::llround(largest / (1 << 20)),
           " MiB the device allocates at once; use \"voxels\"");
    }
    return ValueAtlas::kCorners;
  }
  const bool fits = obstacle.empty() && bytes <= std::min(kCornerAtlasBudget, largest);
  return fits && in.expectedFrames != 1 ? ValueAtlas::kCorners : ValueAtlas::kVoxels;
}

}  // namespace

void validateStep(double step, const Volume& volume) {
  if (!(step > 0.0) || !std::isfinite(step)) fail("step ", step, " must be a positive number of voxels");
  const double diagonal = glm::length(glm::dvec3(volume.dims()));
  if (diagonal / step > kMaxSamplesPerRay) {
    fail("step ", step, " would take ", std::llround(diagonal / step),
         " samples along the volume's diagonal; at most 2^24 per ray (float sample index)");
  }
}

void validateScene(const Scene& scene, const Volume& volume) {
  if (scene.histogramImage()) {
    fail("render_mode \"", nameOf(scene.renderMode),
         "\" is a chart of the histogram (voltra render draws it on the host), not a rendering of the volume");
  }
  if (scene.classification != Classification::kPost && scene.mode != BlendMode::kComposite) {
    fail("classification \"", nameOf(scene.classification), "\" applies to mode composite only (mode is ",
         nameOf(scene.mode), ")");
  }
  validateStep(scene.step, volume);
  validateAnimation(scene);
  if (scene.tile.x * scene.tile.y > 1024) fail("tile ", scene.tile.x, "x", scene.tile.y, " exceeds 1024 invocations");
}

ScenePlan planScene(const PlanInputs& in) {
  validateScene(in.scene, in.volume);
  const RaycastVariant wanted = raycastVariant(in.scene, in.tables.rampsOrNull());
  const int apron = apronFor(wanted);
  ScenePlan plan;
  const int brickSize = in.scene.brickSize ? *in.scene.brickSize : autoBrickSize(in, wanted, apron);
  plan.bricks = makeBrickLayout(in.volume.dims(), brickSize, apron);
  plan.bricks.wholeVolume = chooseWholeVolumeSlot(in, wanted, apron, [&] {
    const BrickPlan resident = planBricks(plan.bricks, in.cells, skipCriteria(in.scene, in.tables), wanted.skipping);
    return double(resident.residentCount) * volumeOf(glm::dvec3(plan.bricks.slotSize()));
  });
  plan.valueAtlas = chooseValueAtlas(in, wanted, plan.bricks);

  // The atlases this variant reads: value (+gradient when stored), or pre-classified
  // colour plus a value(+gradient) atlas when shading needs a gradient.
  const bool storedGradient = wanted.gradientSource == shader::kGradientStored;
  const AtlasEncoding valueAtlas = plan.valueAtlas == ValueAtlas::kCorners
                                       ? *cornerEncoding(in.volume.type())
                                       : valueEncoding(in.volume.type(), storedGradient);
  if (wanted.classification == shader::kClassificationPre) {
    plan.encodings.push_back(AtlasEncoding::kClassified16);
    if (wanted.gradientSource != shader::kGradientNone) plan.encodings.push_back(valueAtlas);
  } else {
    plan.encodings.push_back(valueAtlas);
  }
  // Rays never read past a slot's apron, so the border is never sampled. With clamp-to-edge
  // lavapipe filters an 8-bit atlas with 8-bit weights (up to 9/255 off in a composite);
  // clamp-to-border keeps it on its float path, as for R16, at 2-3% of the frame (measured
  // on the bench workload), so only R8 atlases get it.
  plan.clampToBorder =
      std::find(plan.encodings.begin(), plan.encodings.end(), AtlasEncoding::kValue8) != plan.encodings.end();
  plan.variant = plannedVariant(in.scene, in.tables.rampsOrNull(), plan);
  return plan;
}

RaycastVariant plannedVariant(const Scene& scene, const TransferRamps* ramps, const ScenePlan& plan) {
  RaycastVariant variant = raycastVariant(scene, ramps);
  variant.occupancyParts = pageTableHoldsParts(plan.bricks.brickSize);
  variant.cornerBits = cornerBits(plan.encodings.front());
  variant.wholeVolumeAtlas = plan.bricks.wholeVolume;
  return variant;
}

Scene plannedSettings(Scene scene, const ScenePlan& plan) {
  scene.brickSize = plan.bricks.brickSize;
  scene.valueAtlas = plan.valueAtlas;
  scene.atlasSlots = plan.bricks.wholeVolume ? AtlasSlots::kWholeVolume : AtlasSlots::kPerBrick;
  return scene;
}

bool tilesByBricks(const RaycastVariant& variant) {
  return variant.skipping && (variant.mode == shader::kModeComposite || variant.mode == shader::kModeMip ||
                              variant.mode == shader::kModeMinip);
}

}  // namespace voltra
