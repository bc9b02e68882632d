// The scene's `animation` key as validated data (docs/transitions.md): a transition of the
// animated voxels between two representations at one global parameter t = k / 2^24.
// engine/anim turns it, with the volume's attributes, into each frame's TransitionState.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene_enums.hpp"

namespace voltra {

// t = k / 2^24 with integer k in [0, 2^24] everywhere (D11): the finest step of t.
constexpr uint32_t kTransitionSteps = 1u << 24;

// A region of the 2D histogram (intensity x gradient magnitude) in its normalized
// coordinates: u = windowed intensity in [0, 1] (the intensity axis spans the window),
// v = m / m_max in [0, 1] (the gradient axis spans [0, m_max] of the animated voxels), so a
// region drawn over the histogram's image holds the voxels that image places in it.
struct HistogramRectangle {
  glm::dvec2 min{0.0};
  glm::dvec2 max{1.0};
  bool operator==(const HistogramRectangle&) const = default;
};
struct HistogramDisc {
  glm::dvec2 centre{0.5};
  double radius = 0.5;
  bool operator==(const HistogramDisc&) const = default;
};
using HistogramRegion = std::variant<HistogramRectangle, HistogramDisc>;

// Restricts the animated voxels (those the transfer function shows) further; every part
// given must hold. Window in raw values; sphere and box in world coordinates, tested at
// the voxel's centre; histogram (trajectories.select only) in the 2D histogram's
// normalized coordinates, tested at the voxel's attributes (anim/neighbourhood.hpp).
struct VoxelSelection {
  std::optional<glm::dvec2> window;
  struct Sphere {
    glm::dvec3 centre{0.0};
    double diameter = 0.0;
    bool operator==(const Sphere&) const = default;
  };
  std::optional<Sphere> sphere;
  struct Box {
    glm::dvec3 min{0.0};
    glm::dvec3 max{0.0};
    bool operator==(const Box&) const = default;
  };
  std::optional<Box> box;
  std::optional<HistogramRegion> histogram;
  bool empty() const { return !window && !sphere && !box && !histogram; }
  // A sphere or box: decided by the voxel's position, through a mask of the volume.
  bool positional() const { return sphere || box; }
  bool operator==(const VoxelSelection&) const = default;
};

struct DelaySettings {
  DelayAttribute attribute = DelayAttribute::kZ;
  DelayOrder order = DelayOrder::kAscending;
  std::optional<double> value = 0.0;  // nullopt: "optimal" (D9)
  // n_min of (5.17): the fewest values of t a level may get; bounds the optimal delay. 256
  // lets every level count up to 65536 (16-bit data, one bin per value) take d = Q - 1.
  uint32_t minSteps = 256;
};

// A representation's local frame to world: "right" of the volume by default, or a matrix.
struct RepresentationPlacement {
  std::optional<glm::dmat4> matrix;  // nullopt: beside the volume (anim/representation.hpp)
};

// The neighbourhood whose trajectories are drawn as illuminated lines (the scene key
// `trajectories`, thesis §6.1.2): the animated voxels `select` keeps, at most `maxLines` of
// them (the first in splat order), each curve in `segments` pieces. Drawn by the line pass
// with the `lines` settings (width, opacity, rasterization, lighting).
// The neighbourhood's voxels tinted towards `color` by `strength` wherever they are drawn:
// in the raycast volume and as splats on their way and in the histogram (linking, thesis
// §6.1.2; lib/highlight.glsl). Every voxel of the neighbourhood, not only those with lines.
struct NeighbourhoodHighlight {
  glm::dvec3 color{1.0, 0.85, 0.1};
  double strength = 0.6;
  bool operator==(const NeighbourhoodHighlight&) const = default;
};

struct TrajectorySettings {
  VoxelSelection select;
  int maxLines = 256;
  int segments = 32;
  std::optional<NeighbourhoodHighlight> highlight;
};

// More than two endpoints (thesis §5.2.2, D7, D8): the representations sit at the vertices
// of a 2D polygon, a weight point in it gives each its weight (barycentric in a triangle,
// mean value coordinates beyond), and the transition runs from the weight state of `from`
// to that of `to`, each voxel on the straight line between its two blended positions.
struct WeightStates {
  std::vector<Representation> representations;  // distinct, at least 3
  std::vector<glm::dvec2> polygon;              // one vertex per representation
  glm::dvec2 from{0.0};
  glm::dvec2 to{0.0};
};

struct AnimationSettings {
  Representation from = Representation::kVolume;  // unused with `endpoints`
  Representation to = Representation::kHistogram2d;
  std::optional<WeightStates> endpoints;
  uint32_t k = 0;  // t = k / 2^24; the key `t` is rounded to it
  int degree = 1;
  double lift = 1.0;     // D5: l, in the histogram's local units (1 = one plane width)
  double outward = 1.0;  // D5: kappa of the cubic's outward point
  DelaySettings delay;
  PtfKind ptf = PtfKind::kIdentity;
  std::vector<glm::dvec2> ptfPoints;  // PtfKind::kPoints: (t, t') in the order of departure
  double ptfUniformShare = 0.1;       // D13: beta
  Easing easing = Easing::kNone;
  TransitionSplit split = TransitionSplit::kAnalytic;
  // Every voxel's destination is its own grid position: the splats replace the raycast
  // voxel for voxel, so the image must not change with t (a check of the split).
  bool frozen = false;
  std::optional<TrajectorySettings> trajectories;
  VoxelSelection select;
  int intensityBins = 256;
  int gradientBins = 256;
  HistogramScale histogramScale = HistogramScale::kLog;
  // Indexed by Representation; the volume's entry is unused (its frame is the volume's own).
  std::array<RepresentationPlacement, 4> placements;

  bool reverse() const { return !endpoints && to == Representation::kVolume; }
  // The histograms the transition uses, in order: the one of from/to, or the endpoints'.
  std::vector<Representation> histograms() const {
    if (!endpoints) return {reverse() ? from : to};
    std::vector<Representation> result;
    for (const Representation r : endpoints->representations)
      if (r != Representation::kVolume) result.push_back(r);
    return result;
  }
  double t() const { return double(k) / double(kTransitionSteps); }
};

}  // namespace voltra
