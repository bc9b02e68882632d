// Pre-integrated classification (Engel, Kraus and Ertl 2001): a 2D table over the
// windowed values at the front and back of a slab one step long, holding the slab's
// premultiplied colour and opacity when the value varies linearly between them. Thin
// features of the transfer function that fall between two samples still contribute.
// Built whenever the transfer function or the step changes, by integrating the same
// emission-absorption model as post-classification on fine sub-steps in double:
// extinction -log(1 - alpha(w)) per voxel, emission proportional to it, so a constant
// slab gives exactly the post-classified step (c alpha_step, alpha_step).
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "volume/transfer_function.hpp"

namespace voltra {

struct PreintegrationTable {
  int size = 0;             // entries per axis, at windowed values i / (size - 1)
  double stepRatio = 1.0;   // slab length in voxel units
  std::vector<float> rgba;  // size * size * 4; row = front value, column = back value

  // Bilinear lookup in double: the C++ twin of the shader's texture lookup.
  glm::dvec4 lookup(double front, double back) const;
  // Largest opacity a lookup with both values in [lo, hi] can return.
  double maxOpacity(double lo, double hi) const;
  glm::dvec4 entry(int front, int back) const;
};

// `size` entries per axis; the transfer function is read through `lut` (its per-voxel
// opacities, stepRatio 1) so that pre- and post-classification share one TF sampling.
PreintegrationTable bakePreintegrationTable(const TransferLut& perVoxel, int size, double stepRatio);

}  // namespace voltra
