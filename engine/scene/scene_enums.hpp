// The scene's enumerations and their names, one table each. The parser, the report writer
// and the study's sweeps read these tables, so every name is spelled in one place; the
// shader constants a value selects are tied to it in engine/plan/raycast_variant.cpp.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace voltra {

enum class BlendMode { kComposite, kMip, kMinip, kAverage, kAdditive, kIsosurface };
enum class Interpolation { kNearest, kTrilinear };
enum class Classification { kPost, kPre, kPreintegrated };
enum class GradientMethod { kStored, kOnTheFly };
enum class Projection { kPerspective, kOrthographic };
enum class LightType { kHeadlight, kDirectional };
// How post-classified composite samples read the transfer function: "auto" evaluates it
// exactly where the shader can (see exactTransfer), "table" always reads the baked table,
// "exact" requires the exact evaluation and is an error where it is not possible.
enum class TransferEvaluation { kAuto, kTable, kExact };
// What the value atlas holds: "voxels" one texel per voxel, filtered by the sampler;
// "corners" the eight voxels of each cell per texel, one load per trilinear sample at
// eight times the memory; "auto" corners where they apply and fit (plan/scene_plan.hpp).
enum class ValueAtlas { kAuto, kVoxels, kCorners };
// How the atlas holds the bricks: "per_brick" a slot per resident brick, so transparent
// bricks take no memory; "whole_volume" one slot for all of them, where rays sample from
// their first occupied brick to their last without a page lookup in between (composite
// only); "auto" the whole volume where it fits (plan/scene_plan.hpp).
enum class AtlasSlots { kAuto, kPerBrick, kWholeVolume };
// Who draws the volume: the raycaster, point-sprite splats of its voxels, or both on
// either side of a grid plane (HybridSplit), each voxel by exactly one of them. The
// histogram modes draw no volume: a chart of a histogram of the animated voxels on its
// own (anim/histogram_image.hpp), made on the CPU.
enum class RenderMode { kRaycast, kSplats, kHybrid, kHistogram2d, kHistogramIntensity, kHistogramGradient };
enum class Axis { kX, kY, kZ };
// A splat's footprint: a truncated Gaussian (peak 1) or the flat point square.
enum class SplatKernel { kGaussian, kFlat };
// The order splats blend in: index order, back to front per frame, or weighted blended
// order-independent transparency (McGuire and Bavoil 2013).
enum class SplatBlend { kUnsorted, kSorted, kWeightedOit };
// How splats and lines meet the raycast volume: inserted into each ray's march at their
// depth ("in_ray"), or drawn over the finished raycast with a test against its termination
// depth ("over": right only where the volume is opaque).
enum class GeometryCompositing { kInRay, kOver };
// The rasterization of lines: the device's own, or VK_EXT_line_rasterization's modes.
enum class LineMode { kDefault, kRectangular, kBresenham, kSmooth };
// Transitions (docs/transitions.md): where voxels start and end, the attribute that staggers
// their departure and in which order, the parameter transfer function, easing of each
// voxel's own parameter, how the raycaster leaves out voxels that have moved, 1D bar heights.
enum class Representation { kVolume, kHistogramIntensity, kHistogramGradient, kHistogram2d };
enum class DelayAttribute { kX, kY, kZ, kIntensity, kGradient };
enum class DelayOrder { kAscending, kDescending };
enum class PtfKind { kIdentity, kCdf, kPoints };
enum class Easing { kNone, kSmoothstep, kCubic };
enum class TransitionSplit { kAnalytic, kCells };
enum class HistogramScale { kLog, kLinear };

template <typename Enum>
struct NamedValue {
  Enum value;
  std::string_view name;
};

// EnumNames<E>::kTable lists every value of E with its scene-file name, in declaration order.
template <typename Enum>
struct EnumNames;

template <>
struct EnumNames<BlendMode> {
  static constexpr NamedValue<BlendMode> kTable[] = {
      {BlendMode::kComposite, "composite"}, {BlendMode::kMip, "mip"},           {BlendMode::kMinip, "minip"},
      {BlendMode::kAverage, "average"},     {BlendMode::kAdditive, "additive"}, {BlendMode::kIsosurface, "isosurface"}};
};
template <>
struct EnumNames<Interpolation> {
  static constexpr NamedValue<Interpolation> kTable[] = {{Interpolation::kNearest, "nearest"},
                                                         {Interpolation::kTrilinear, "trilinear"}};
};
template <>
struct EnumNames<Classification> {
  static constexpr NamedValue<Classification> kTable[] = {{Classification::kPost, "post"},
                                                          {Classification::kPre, "pre"},
                                                          {Classification::kPreintegrated, "preintegrated"}};
};
template <>
struct EnumNames<GradientMethod> {
  static constexpr NamedValue<GradientMethod> kTable[] = {{GradientMethod::kStored, "stored"},
                                                          {GradientMethod::kOnTheFly, "on_the_fly"}};
};
template <>
struct EnumNames<Projection> {
  static constexpr NamedValue<Projection> kTable[] = {{Projection::kPerspective, "perspective"},
                                                      {Projection::kOrthographic, "orthographic"}};
};
template <>
struct EnumNames<LightType> {
  static constexpr NamedValue<LightType> kTable[] = {{LightType::kHeadlight, "headlight"},
                                                     {LightType::kDirectional, "directional"}};
};
template <>
struct EnumNames<TransferEvaluation> {
  static constexpr NamedValue<TransferEvaluation> kTable[] = {{TransferEvaluation::kAuto, "auto"},
                                                              {TransferEvaluation::kTable, "table"},
                                                              {TransferEvaluation::kExact, "exact"}};
};
template <>
struct EnumNames<ValueAtlas> {
  static constexpr NamedValue<ValueAtlas> kTable[] = {
      {ValueAtlas::kAuto, "auto"}, {ValueAtlas::kVoxels, "voxels"}, {ValueAtlas::kCorners, "corners"}};
};
template <>
struct EnumNames<AtlasSlots> {
  static constexpr NamedValue<AtlasSlots> kTable[] = {
      {AtlasSlots::kAuto, "auto"}, {AtlasSlots::kPerBrick, "per_brick"}, {AtlasSlots::kWholeVolume, "whole_volume"}};
};

template <>
struct EnumNames<RenderMode> {
  static constexpr NamedValue<RenderMode> kTable[] = {{RenderMode::kRaycast, "raycast"},
                                                      {RenderMode::kSplats, "splats"},
                                                      {RenderMode::kHybrid, "hybrid"},
                                                      {RenderMode::kHistogram2d, "histogram2d"},
                                                      {RenderMode::kHistogramIntensity, "histogram_intensity"},
                                                      {RenderMode::kHistogramGradient, "histogram_gradient"}};
};
template <>
struct EnumNames<Axis> {
  static constexpr NamedValue<Axis> kTable[] = {{Axis::kX, "x"}, {Axis::kY, "y"}, {Axis::kZ, "z"}};
};
template <>
struct EnumNames<SplatKernel> {
  static constexpr NamedValue<SplatKernel> kTable[] = {{SplatKernel::kGaussian, "gaussian"},
                                                       {SplatKernel::kFlat, "flat"}};
};
template <>
struct EnumNames<SplatBlend> {
  static constexpr NamedValue<SplatBlend> kTable[] = {
      {SplatBlend::kUnsorted, "unsorted"}, {SplatBlend::kSorted, "sorted"}, {SplatBlend::kWeightedOit, "weighted_oit"}};
};
template <>
struct EnumNames<GeometryCompositing> {
  static constexpr NamedValue<GeometryCompositing> kTable[] = {{GeometryCompositing::kInRay, "in_ray"},
                                                               {GeometryCompositing::kOver, "over"}};
};
template <>
struct EnumNames<LineMode> {
  static constexpr NamedValue<LineMode> kTable[] = {{LineMode::kDefault, "default"},
                                                    {LineMode::kRectangular, "rectangular"},
                                                    {LineMode::kBresenham, "bresenham"},
                                                    {LineMode::kSmooth, "smooth"}};
};

template <>
struct EnumNames<Representation> {
  static constexpr NamedValue<Representation> kTable[] = {{Representation::kVolume, "volume"},
                                                          {Representation::kHistogramIntensity, "histogram_intensity"},
                                                          {Representation::kHistogramGradient, "histogram_gradient"},
                                                          {Representation::kHistogram2d, "histogram2d"}};
};
template <>
struct EnumNames<DelayAttribute> {
  static constexpr NamedValue<DelayAttribute> kTable[] = {{DelayAttribute::kX, "x"},
                                                          {DelayAttribute::kY, "y"},
                                                          {DelayAttribute::kZ, "z"},
                                                          {DelayAttribute::kIntensity, "intensity"},
                                                          {DelayAttribute::kGradient, "gradient"}};
};
template <>
struct EnumNames<DelayOrder> {
  static constexpr NamedValue<DelayOrder> kTable[] = {{DelayOrder::kAscending, "ascending"},
                                                      {DelayOrder::kDescending, "descending"}};
};
template <>
struct EnumNames<PtfKind> {
  static constexpr NamedValue<PtfKind> kTable[] = {
      {PtfKind::kIdentity, "identity"}, {PtfKind::kCdf, "cdf"}, {PtfKind::kPoints, "points"}};
};
template <>
struct EnumNames<Easing> {
  static constexpr NamedValue<Easing> kTable[] = {
      {Easing::kNone, "none"}, {Easing::kSmoothstep, "smoothstep"}, {Easing::kCubic, "cubic"}};
};
template <>
struct EnumNames<TransitionSplit> {
  static constexpr NamedValue<TransitionSplit> kTable[] = {{TransitionSplit::kAnalytic, "analytic"},
                                                           {TransitionSplit::kCells, "cells"}};
};
template <>
struct EnumNames<HistogramScale> {
  static constexpr NamedValue<HistogramScale> kTable[] = {{HistogramScale::kLog, "log"},
                                                          {HistogramScale::kLinear, "linear"}};
};

template <typename Enum>
constexpr std::span<const NamedValue<Enum>> enumTable() {
  return EnumNames<Enum>::kTable;
}

// The scene-file name of a value.
template <typename Enum>
constexpr std::string_view nameOf(Enum value) {
  for (const auto& entry : enumTable<Enum>()) {
    if (entry.value == value) return entry.name;
  }
  return "?";
}

template <typename Enum>
constexpr std::optional<Enum> valueNamed(std::string_view name) {
  for (const auto& entry : enumTable<Enum>()) {
    if (entry.name == name) return entry.value;
  }
  return std::nullopt;
}

// "\"a\", \"b\", \"c\"": for error messages listing the choices.
template <typename Enum>
std::string quotedNames() {
  std::string names;
  for (const auto& entry : enumTable<Enum>()) {
    names += names.empty() ? "\"" : ", \"";
    names += entry.name;
    names += "\"";
  }
  return names;
}

// Every table lists every value once, in declaration order (so a value's index is its position).
template <typename Enum>
constexpr bool tableIsComplete(int count) {
  const auto table = enumTable<Enum>();
  if (int(table.size()) != count) return false;
  for (int i = 0; i < count; ++i) {
    if (static_cast<int>(table[i].value) != i) return false;
  }
  return true;
}
static_assert(tableIsComplete<BlendMode>(6) && tableIsComplete<Interpolation>(2) &&
              tableIsComplete<Classification>(3) && tableIsComplete<GradientMethod>(2) &&
              tableIsComplete<Projection>(2) && tableIsComplete<LightType>(2) &&
              tableIsComplete<TransferEvaluation>(3) && tableIsComplete<ValueAtlas>(3) &&
              tableIsComplete<AtlasSlots>(3) && tableIsComplete<RenderMode>(6) && tableIsComplete<Axis>(3) &&
              tableIsComplete<SplatKernel>(2) && tableIsComplete<SplatBlend>(3) &&
              tableIsComplete<GeometryCompositing>(2) && tableIsComplete<LineMode>(4) &&
              tableIsComplete<Representation>(4) && tableIsComplete<DelayAttribute>(5) &&
              tableIsComplete<DelayOrder>(2) && tableIsComplete<PtfKind>(3) && tableIsComplete<Easing>(3) &&
              tableIsComplete<TransitionSplit>(2) && tableIsComplete<HistogramScale>(2));

}  // namespace voltra
