#include "plan/transition_plan.hpp"

#include <algorithm>

#include "anim/histogram.hpp"
#include "anim/neighbourhood.hpp"
#include "anim/polygon_weights.hpp"
#include "anim/representation.hpp"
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

// Every animated voxel's position in `histogram`, in its local frame.
std::vector<glm::dvec3> histogramPositions(const AnimationSettings& animation, const anim::VoxelAttributes& attributes,
                                           Representation histogram) {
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

// The weights of the start and end states, one per endpoint (D7); fails for a polygon
// without area, naming it.
struct EndpointWeights {
  std::vector<double> from, to;
};
EndpointWeights endpointWeights(const WeightStates& states) {
  try {
    return {anim::weightState(states.from, states.polygon), anim::weightState(states.to, states.polygon)};
  } catch (const Error& error) {
    fail("animation.endpoints.polygon: ", error.what());
  }
}

// A state is the volume's alone when its weight there is exactly 1 (a point on its vertex).
bool isVolumeState(const WeightStates& states, const std::vector<double>& weights) {
  for (std::size_t i = 0; i < weights.size(); ++i)
    if (states.representations[i] == Representation::kVolume) return weights[i] == 1.0;
  return false;
}

}  // namespace

int raycastKeepRule(const Scene& scene) {
  if (!scene.animation) return shader::kKeepAll;
  const AnimationSettings& animation = *scene.animation;
  if (coordinateAxis(animation.delay.attribute) && !animation.select.empty()) return shader::kKeepByCoordinate;
  // Coordinates crop the box; the intensity rule then only keeps nothing once all have left.
  return animation.delay.attribute == DelayAttribute::kGradient ? shader::kKeepByGradient : shader::kKeepByIntensity;
}

// The voxels whose centres the selection's sphere and box hold, whatever their values.
VoxelMask positionalSelection(const Volume& volume, const VoxelSelection& select) {
  VoxelSelection where = select;
  where.window.reset();
  where.histogram.reset();
  return voxelMask(volume.dims(), [&](glm::ivec3 v) { return anim::selected(volume, where, v, 0.0); });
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
  if (animation.endpoints) {
    if (animation.degree != 1)
      fail("animation.degree: weight states move each voxel on a straight line (D8); the degree is ", animation.degree);
    if (animation.frozen)
      fail(
          "animation.frozen: pins the voxels of a transition between the volume and one histogram, not of weight "
          "states");
    endpointWeights(*animation.endpoints);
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
  model.positional = animation.select.positional();
  if (model.positional) model.selection = positionalSelection(volume, animation.select);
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
  const auto gridPosition = [&](const anim::AnimatedVoxel& voxel) {
    return glm::dvec3(toWorld * glm::dvec4(glm::dvec3(voxel.grid) + 0.5, 1.0));
  };
  model.volumeCentre = glm::dvec3(toWorld * glm::dvec4(0.5 * glm::dvec3(volume.dims()), 1.0));
  model.outward = animation.outward;
  model.degree = animation.frozen ? 1 : animation.degree;
  model.reverseCurve = model.settings.reverse;
  model.gridShare = model.settings.reverse ? GridShare::kAfterArrival : GridShare::kUntilDeparture;

  // Each voxel's two ends in the world, in voxel order (D5, D8).
  std::vector<glm::dvec3> origins(attributes.voxels.size()), destinations(attributes.voxels.size());
  if (animation.endpoints) {
    const WeightStates& states = *animation.endpoints;
    const EndpointWeights weights = endpointWeights(states);
    const bool fromVolume = isVolumeState(states, weights.from), toVolume = isVolumeState(states, weights.to);
    if (fromVolume && toVolume) {
      log::warning("animation.endpoints: from and to are both the volume's vertex; nothing moves");
      model.active = false;
      return model;
    }
    model.gridShare = fromVolume ? GridShare::kUntilDeparture : toVolume ? GridShare::kAfterArrival : GridShare::kNever;
    model.settings.reverse = model.gridShare == GridShare::kAfterArrival;
    model.reverseCurve = false;  // origin and destination are the two states' own ends
    for (std::size_t i = 0; i < states.representations.size(); ++i) {
      const Representation r = states.representations[i];
      const std::vector<glm::dvec3> positions =
          r == Representation::kVolume ? std::vector<glm::dvec3>{} : histogramPositions(animation, attributes, r);
      const glm::dmat4 frame = placementOf(volume, animation, r);
      for (std::size_t v = 0; v < attributes.voxels.size(); ++v) {
        const glm::dvec3 x = r == Representation::kVolume ? gridPosition(attributes.voxels[v])
                                                          : glm::dvec3(frame * glm::dvec4(positions[v], 1.0));
        origins[v] += weights.from[i] * x;
        destinations[v] += weights.to[i] * x;
      }
    }
  } else {
    const Representation histogram = animation.histograms().front();
    const glm::dmat4 placement = placementOf(volume, animation, histogram);
    model.liftWorld = glm::dvec3(placement * glm::dvec4(0.0, 0.0, animation.lift, 0.0));
    const std::vector<glm::dvec3> local =
        animation.frozen ? std::vector<glm::dvec3>{} : histogramPositions(animation, attributes, histogram);
    for (std::size_t v = 0; v < attributes.voxels.size(); ++v) {
      origins[v] = gridPosition(attributes.voxels[v]);
      // Frozen: every voxel's destination is its own grid position (the exactly-once check).
      destinations[v] = animation.frozen ? origins[v] : glm::dvec3(placement * glm::dvec4(local[v], 1.0));
    }
  }
  const auto toFloat = [](glm::dvec3 p, float(&out)[3]) {
    for (int i = 0; i < 3; ++i) out[i] = float(p[i]);
  };
  model.splats.splats.reserve(order.size());
  model.records.reserve(order.size());
  for (const uint32_t v : order) {
    const anim::AnimatedVoxel& voxel = attributes.voxels[v];
    const glm::dvec3 gradient = anim::indexGradient(volume, voxel.grid);
    model.splats.splats.push_back(
        {voxel.index, float(voxel.intensity), {float(gradient.x), float(gradient.y), float(gradient.z)}});
    shader::TransitionRecord record{};
    toFloat(origins[v], record.origin);
    toFloat(destinations[v], record.destination);
    record.position = uint32_t(model.settings.positionOf(int(model.levels.levelOfVoxel[v])));
    model.records.push_back(record);
  }
  if (animation.trajectories) {
    const TrajectorySettings& wanted = *animation.trajectories;
    model.trajectories.segments = wanted.segments;
    std::vector<glm::ivec3> highlighted;
    for (std::size_t i = 0; i < order.size(); ++i) {
      const anim::AnimatedVoxel& voxel = attributes.voxels[order[i]];
      if (!anim::inNeighbourhood(volume, wanted.select, voxel, attributes.gradientMax)) continue;
      if (wanted.highlight) highlighted.push_back(voxel.grid);
      // Frozen voxels do not travel: no lines (the highlight still shows where they are).
      if (animation.frozen || ++model.neighbourhood > std::size_t(wanted.maxLines)) continue;
      shader::TrajectorySource source{};
      std::copy(std::begin(model.records[i].origin), std::end(model.records[i].origin), source.origin);
      std::copy(std::begin(model.records[i].destination), std::end(model.records[i].destination), source.destination);
      source.color = glm::vec4(glm::vec3(scene.transferFunction.evaluate(voxel.intensity)), 1.0f);
      model.trajectories.sources.push_back(source);
    }
    model.highlight = voxelMask(highlighted);
    if (model.neighbourhood > model.trajectories.sources.size()) {
      log::warning("trajectories: the neighbourhood holds ", model.neighbourhood,
                   " animated voxels; drawing the first ", model.trajectories.sources.size(),
                   " (trajectories.max_lines)");
    }
  }
  if (stacksSplats(scene)) {
    model.stacks =
        splatStacks(model.splats.splats, model.records, model.highlight, volume.dims(), model.settings.reverse);
  }
  return model;
}

TransitionFrame transitionFrame(const TransitionModel& model, glm::ivec3 volumeDims, uint32_t k) {
  if (k > kTransitionSteps) fail("animation step ", k, " lies beyond 2^24 (t = k / 2^24 in [0, 1])");
  TransitionFrame frame;
  frame.crop = {glm::dvec3(0.0), glm::dvec3(volumeDims), false};
  frame.keep.rule = model.keepRule;
  frame.keep.selected = model.selectedWindowed;
  frame.keep.positional = model.positional;
  if (!model.active) return frame;
  frame.state = anim::transitionState(model.settings, model.offsets, k);
  if (model.gridShare == GridShare::kNever) {
    // Between two blended states no animated voxel is in the grid: all are splats, always.
    frame.state.splats = {0, model.offsets.back()};
    frame.state.splatsAtDestination = model.offsets[frame.state.arrived];
    frame.state.raycastFirstLevel = frame.state.raycastEndLevel = 0;
  }
  const anim::TransitionState& state = frame.state;
  frame.positionParameters.assign(std::size_t(model.settings.levels), 0.0f);
  for (uint32_t p = 0; p < state.arrived; ++p) frame.positionParameters[p] = 1.0f;
  for (const anim::MovingLevel& moving : state.moving) frame.positionParameters[moving.position] = float(moving.ta);
  if (!model.stacks.empty()) {
    // At rest in the histogram: forward the arrived prefix, reverse the suffix not yet departed.
    const uint64_t total = model.offsets.back(), notDeparted = model.offsets[state.departed];
    frame.stacks = stackFrame(model.stacks, model.settings.reverse ? anim::RecordRange{notDeparted, total - notDeparted}
                                                                   : anim::RecordRange{0, state.splatsAtDestination});
  }

  const uint32_t first = state.raycastFirstLevel, end = state.raycastEndLevel;
  constexpr double kInf = RaycastKeep::kInf;
  if (const std::optional<int> axis = coordinateAxis(model.levels.attribute)) {
    // The kept voxel planes [lo, hi) along the axis, open where they reach the volume's end.
    const uint32_t levels = uint32_t(model.settings.levels);
    const double lo = first == 0 ? -kInf : double(model.levels.firstBin + int(first));
    const double hi = end == levels ? kInf : double(model.levels.firstBin + int(end));
    if (model.keepRule == shader::kKeepByCoordinate) {
      // Compared with the sample's coordinate: the unselected voxels of the departed planes stay.
      frame.keep.axis = *axis;
      frame.keep.kept = first < end ? glm::dvec2(lo, hi) : glm::dvec2(kInf, kInf);
    } else if (first < end) {
      frame.crop.lo[*axis] = std::max(lo, 0.0);
      frame.crop.hi[*axis] = std::min(hi, double(volumeDims[*axis]));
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
