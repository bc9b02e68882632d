// 1D transfer functions: control points (value, r, g, b, alpha) over windowed values in
// [0, 1], piecewise linear, constant beyond the first and last point. Alpha is opacity
// per unit voxel length. The GPU reads a baked table (TransferLut) whose entries hold
// colour and the opacity of one step, linearly interpolated between entries.
#pragma once

#include <utility>
#include <vector>

#include <glm/glm.hpp>

namespace voltra {

struct ControlPoint {
  double value = 0.0;
  glm::dvec4 rgba{0.0};
};

class TransferFunction {
 public:
  // Points must be finite, in [0, 1], with non-decreasing values (equal values make a
  // jump); throws voltra::Error naming the offending point.
  explicit TransferFunction(std::vector<ControlPoint> points);
  // Grey ramp: transparent black at 0 to opaque white at 1.
  static TransferFunction ramp();

  glm::dvec4 evaluate(double windowed) const;
  // Largest alpha over the windowed values [lo, hi] (at its ends or at a point inside).
  double maxAlpha(double lo, double hi) const;
  const std::vector<ControlPoint>& points() const { return points_; }

 private:
  std::vector<ControlPoint> points_;
};

struct TransferLut {
  int size = 0;
  double stepRatio = 1.0;   // the alphas are 1 - (1 - alpha)^stepRatio
  std::vector<float> rgba;  // size * 4, entry i at windowed value i / (size - 1)

  // What the shader's linear texture lookup returns, in double: the C++ twin of
  // lookupTransfer() in shaders/lib/classification.glsl.
  glm::dvec4 lookup(double windowed) const;
  // Largest step opacity the lookup can return for a windowed value in [lo, hi]
  // (exact: interpolation never exceeds the entries it interpolates).
  double maxOpacity(double lo, double hi) const;
  // The entries [first, last] whose interpolation gives the lookups of [lo, hi].
  std::pair<int, int> entriesSpanned(double lo, double hi) const;
  // (scale, offset) mapping a windowed value to the normalized texture coordinate.
  glm::dvec2 textureCoordinateMap() const { return {double(size - 1) / size, 0.5 / size}; }
};

TransferLut bakeTransferLut(const TransferFunction& function, int size, double stepRatio);

}  // namespace voltra
