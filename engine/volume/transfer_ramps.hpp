// The transfer function evaluated exactly, without a table: a base value plus clamped
// ramps over the windowed value w,
//   f(w) = base + sum_i delta_i * clamp((w - start_i) * rate_i + bias_i, 0, 1),
// one ramp per piece of the piecewise-linear function (rate = 1 / width; a jump, two
// points at one value, is a ramp of rate kJumpRate that is already full at its start, so
// f is right-continuous like TransferFunction::evaluate, to within 2^-40 below the jump,
// far below a float ulp of the shader's windowed values). Each term stays within the
// piece's own change, so no cancellation builds up in float. Opacity and colour keep
// separate lists: pieces that do not change a channel cost nothing in its list.
//
// Why: on lavapipe the table's linear 1D filter is a gather, lane by lane; a handful of
// ramps is plain 8-wide arithmetic (measured on the bench's unshaded frame: 12% faster).
// The step opacity 1 - (1 - alpha)^r is then computed per sample, which stays cheap and
// exact for r = 2^e (opacityForPowerOfTwo); other steps keep the table.
// GLSL twin: classifyExact in shaders/lib/classification.glsl.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "volume/transfer_function.hpp"

namespace voltra {

struct TransferRamp {
  double start = 0.0;
  double rate = 0.0;
  double bias = 0.0;
  glm::dvec4 delta{0.0};

  double weight(double windowed) const;
};

// Most ramps per list the shader evaluates (its loops are unrolled to a capacity of
// 0, 1, 2, 4 or 8); a function with more pieces keeps the table. Measured on the bench's
// unshaded frame: 8 ramps in each list cost what the table costs (245-250 ms against
// 238-251), 16 in each 1.45 times as much.
constexpr int kMaxTransferRamps = 8;
// Rate of a jump: far steeper than one float ulp of a windowed value (2^-24).
constexpr double kJumpRate = 1099511627776.0;  // 2^40
// Pieces whose colours lie within this of one straight line are one colour ramp (the
// bench's colour is a ramp given at six digits through four points).
constexpr double kColorMergeTolerance = 1e-5;
// Step ratios 2^e the per-sample opacity correction handles.
constexpr int kMinStepExponent = -6, kMaxStepExponent = 6;

struct TransferRamps {
  glm::dvec4 base{0.0};             // f at and below the first point
  std::vector<TransferRamp> alpha;  // delta.a only; never merged, so opacity's support is exact
  std::vector<TransferRamp> color;  // delta.rgb only
  int stepExponent = 0;             // step opacity for a step of 2^e voxel lengths

  // Colour and opacity per unit voxel length.
  glm::dvec4 evaluate(double windowed) const;
  // Colour and the opacity of one step: what the shader classifies a sample with.
  glm::dvec4 classify(double windowed) const;
};

// The ramps of `function` (every piece, whatever their number), for a step of 2^e.
TransferRamps makeTransferRamps(const TransferFunction& function, int stepExponent);

// e with stepRatio == 2^e exactly and kMinStepExponent <= e <= kMaxStepExponent.
std::optional<int> powerOfTwoExponent(double stepRatio);

// The ramps when the shader can evaluate them (at most kMaxTransferRamps per list, a step
// ratio of 2^e), else nullopt and `whyNot` says which condition failed.
std::optional<TransferRamps> exactTransferRamps(const TransferFunction& function, double stepRatio,
                                                std::string* whyNot = nullptr);

// The unrolled loop length for `count` ramps: 0, 1, 2, 4 or 8.
int rampCapacity(int count);

// Raises each table entry's opacity to the largest step opacity the exact function takes
// within one entry of it, so that skipping decided on the table (maxOpacity, the support
// counts) never skips a value the exact function gives opacity, such as a spike narrower
// than the table's spacing. Only for a table that is not what the shader reads.
void boundOpacityForSkipping(TransferLut& lut, const TransferFunction& function);

}  // namespace voltra
