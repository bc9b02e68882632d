#include "plan/transition_plan.hpp"

#include "anim/bezier.hpp"
#include "anim/histogram.hpp"
#include "anim/neighbourhood.hpp"
#include "anim/representation.hpp"
#include "anim/trajectory.hpp"
#include "anim/voxel_attributes.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "scene/placement.hpp"

namespace voltra {
namespace {

std::optional<int> coordinateAxis(DelayAttribute attribute) {
  switch (attribute) {
    case DelayAttribute::kX: return 0;
    case DelayAttribute::kY: return 1;
    case DelayAttribute::kZ: return 2;
    default: return std::nullopt;
  }
}

// The histogram a transition travels to, or (reverse) from.
Representation histogramOf(const AnimationSettings& animation) {
  return animation.reverse() ? animation.from : animation.to;
}

std::vector<glm::dvec3> histogramPositions(const AnimationSettings& animation,
                                           const anim::VoxelAttributes& attributes) {
  const Representation histogram = histogramOf(animation);
  anim::RepresentationInputs inputs{.attributes = &attributes, .scale = animation.histogramScale};
  anim::Histogram1d oneD;
  anim::Histogram2d joint;
  switch (histogram) {
    case Representation::kHistogramIntensity:
      oneD = anim::histogram1d(attributes, DelayAttribute::kIntensity, animation.intensityBins);
      inputs.intensity = &oneD;
      break;
    case Representation::kHistogramGradient:
      oneD = anim::histogram1d(attributes, DelayAttribute::kGradient, animation.gradientBins);
      inputs.gradient = &oneD;
      break;
    case Representation::kHistogram2d:
      joint = anim::histogram2d(attributes, animation.intensityBins, animation.gradientBins);
      inputs.joint = &joint;
      break;
    case Representation::kVolume: break;
  }
  return anim::localPositions(histogram, inputs);
}

}  // namespace

int raycastKeepRule(const Scene& scene) {
  if (!scene.animation) return shader::kKeepAll;
  // Coordinates crop the box; the intensity rule then only keeps nothing once all have left.
  return scene.animation->delay.attribute == DelayAttribute::kGradient ? shader::kKeepByGradient
                                                                       : shader::kKeepByIntensity;
}

void validateAnimation(const Scene& scene) {
  if (!scene.animation) return;
  const AnimationSettings& animation = *scene.animation;
  if (scene.renderMode != RenderMode::kHybrid) {
    fail(
        "animation: a transition renders as render_mode \"hybrid\" (raycast in the grid, splats on the way); "
        "render_mode is \"",
        nameOf(scene.renderMode), "\"");
  }
  if (scene.hybrid.index != 0)
    fail("animation: the transition splits the volume itself; hybrid.index does not apply (it is ", scene.hybrid.index,
         ")");
  if (scene.splats.blend == SplatBlend::kSorted) {
    fail(
        "animation: splats.blend \"sorted\" sorts the grid positions on the host, not the splats in motion; use "
        "\"unsorted\" or \"weighted_oit\"");
  }
  if (animation.split == TransitionSplit::kCells)
    fail("animation.split \"cells\" (a per-voxel level volume) is not drawn; use \"analytic\"");
  if (animation.select.sphere || animation.select.box) {
    fail(
        "animation.select: the raycaster's split tests sample values, so a sphere or box cannot be drawn exactly "
        "once; select by \"window\"");
  }
  if (animation.select.window && coordinateAxis(animation.delay.attribute)) {
    fail("animation.select.window with delay by \"", nameOf(animation.delay.attribute),
         "\": the raycaster's crop would take unselected voxels too; delay by intensity or gradient");
  }
}

TransitionModel buildTransition(const Scene& scene, const Volume& volume, const ClassificationTables& tables) {
  TransitionModel model;
  if (!scene.animation) return model;
  validateAnimation(scene);
  const AnimationSettings& animation = *scene.animation;
  const DelayAttribute attribute = animation.delay.attribute;
  const anim::VoxelAttributes attributes =
      anim::computeVoxelAttributes(volume, tables.window, tables.splatLut, animation.select);
  model.levels = anim::quantize(
      attributes, attribute, attribute == DelayAttribute::kGradient ? animation.gradientBins : animation.intensityBins);
  model.keepRule = raycastKeepRule(scene);
  model.gradientPerVoxelUnit = volume.voxelUnit();
  if (animation.select.window) {
    model.selectedWindowed = {
        tables.window.apply((animation.select.window->x - volume.storageOffset()) / volume.storageScale()),
        tables.window.apply((animation.select.window->y - volume.storageOffset()) / volume.storageScale())};
  }
  if (attributes.voxels.empty()) {
    log::warning(
        "animation: no voxel is animated (the transfer function and animation.select leave none); the "
        "volume stays in the grid");
    return model;
  }
  model.active = true;
  model.settings = anim::resolveTransition(animation, model.levels);
  model.offsets = anim::splatLevelOffsets(model.settings, model.levels);
  const std::vector<uint32_t> order = anim::splatOrder(model.settings, model.levels);

  const glm::dmat4 toWorld = volumePlacement(volume);
  const glm::dmat4 placement = placementOf(volume, animation, histogramOf(animation));
  const std::vector<glm::dvec3> local =
      animation.frozen ? std::vector<glm::dvec3>{} : histogramPositions(animation, attributes);
  model.degree = animation.frozen ? 1 : animation.degree;
  model.liftWorld = glm::dvec3(placement * glm::dvec4(0.0, 0.0, animation.lift, 0.0));
  model.volumeCentre = glm::dvec3(toWorld * glm::dvec4(0.5 * glm::dvec3(volume.dims()), 1.0));
  model.outward = animation.outward;
  model.splats.splats.reserve(order.size());
  model.records.reserve(order.size());
  for (const uint32_t v : order) {
    const anim::AnimatedVoxel& voxel = attributes.voxels[v];
    const glm::dvec3 gradient = anim::indexGradient(volume, voxel.grid);
    model.splats.splats.push_back(
        {voxel.index, float(voxel.intensity), {float(gradient.x), float(gradient.y), float(gradient.z)}});
    // Frozen: every voxel's destination is its own grid position (the exactly-once check).
    const glm::dvec3 destination = animation.frozen
                                       ? glm::dvec3(toWorld * glm::dvec4(glm::dvec3(voxel.grid) + 0.5, 1.0))
                                       : glm::dvec3(placement * glm::dvec4(local[v], 1.0));
    model.records.push_back({{float(destination.x), float(destination.y), float(destination.z)},
                             uint32_t(model.settings.positionOf(int(model.levels.levelOfVoxel[v])))});
  }
  if (animation.trajectories && !animation.frozen) {
    const TrajectorySettings& wanted = *animation.trajectories;
    const anim::TrajectoryShape shape{.degree = animation.degree, .lift = animation.lift, .outward = animation.outward};
    for (const uint32_t v : order) {
      const anim::AnimatedVoxel& voxel = attributes.voxels[v];
      if (!anim::inNeighbourhood(volume, wanted.select, voxel, attributes.gradientMax)) continue;
      if (++model.neighbourhood > std::size_t(wanted.maxLines)) continue;
      const glm::dvec3 grid(toWorld * glm::dvec4(glm::dvec3(voxel.grid) + 0.5, 1.0));
      const anim::ControlPolygon polygon =
          anim::controlPolygon(grid, local[v], placement, model.volumeCentre, shape, model.settings.reverse);
      Polyline line;
      for (int s = 0; s <= wanted.segments; ++s) {
        line.points.push_back(
            anim::deCasteljau<double>(polygon.points, polygon.degree, double(s) / wanted.segments).position);
      }
      line.color = glm::dvec4(glm::dvec3(scene.transferFunction.evaluate(voxel.intensity)), 1.0);
      model.trajectories.push_back(std::move(line));
    }
    if (model.neighbourhood > model.trajectories.size()) {
      log::warning("trajectories: the neighbourhood holds ", model.neighbourhood,
                   " animated voxels; drawing the first ", model.trajectories.size(), " (trajectories.max_lines)");
    }
  }
  return model;
}

TransitionFrame transitionFrame(const TransitionModel& model, glm::ivec3 volumeDims, uint32_t k) {
  if (k > kTransitionSteps) fail("animation step ", k, " lies beyond 2^24 (t = k / 2^24 in [0, 1])");
  TransitionFrame frame;
  frame.crop = {glm::dvec3(0.0), glm::dvec3(volumeDims), false};
  frame.keep.rule = model.keepRule;
  frame.keep.selected = model.selectedWindowed;
  if (!model.active) return frame;
  frame.state = anim::transitionState(model.settings, model.offsets, k);
  const anim::TransitionState& state = frame.state;
  frame.positionParameters.assign(std::size_t(model.settings.levels), 0.0f);
  for (uint32_t p = 0; p < state.arrived; ++p) frame.positionParameters[p] = 1.0f;
  for (const anim::MovingLevel& moving : state.moving) frame.positionParameters[moving.position] = float(moving.ta);

  const uint32_t first = state.raycastFirstLevel, end = state.raycastEndLevel;
  constexpr double kInf = RaycastKeep::kInf;
  if (const std::optional<int> axis = coordinateAxis(model.levels.attribute)) {
    if (first < end) {
      const uint32_t levels = uint32_t(model.settings.levels);
      frame.crop.lo[*axis] = first == 0 ? 0.0 : double(model.levels.firstBin + int(first));
      frame.crop.hi[*axis] = end == levels ? double(volumeDims[*axis]) : double(model.levels.firstBin + int(end));
      frame.crop.cropped = frame.crop.lo[*axis] > 0.0 || frame.crop.hi[*axis] < volumeDims[*axis];
    } else {
      frame.keep.kept = {kInf, kInf};  // every animated voxel has left the grid
    }
    return frame;
  }
  const ValueRange bounds = anim::keptValueBounds(model.levels, first, end);
  frame.keep.kept = {bounds.min, bounds.max};
  if (model.levels.attribute == DelayAttribute::kGradient) frame.keep.kept *= model.gradientPerVoxelUnit;
  return frame;
}

}  // namespace voltra
