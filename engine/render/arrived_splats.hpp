// A transition's arrived splats, reused between frames. Forward, the arrived voxels are a
// prefix of the drawn range of the splat list (positions [0, arrived) depart and arrive
// first), each at its destination with t_a = 1, so with the camera and the classification
// unchanged they blend into the layer the same way every frame. The splat pass keeps the
// layer they leave in an image of its own, draws only the voxels arrived since into it,
// copies it into the frame's layer and draws the voxels in flight over it: the blend runs
// the same operations in the same order as one draw of the whole range, so the frame is the
// same to the bit (ReusedArrivedSplats.GiveTheFrameOfOneDraw). Sorted blending (an
// order by depth) and compositing "over" (splats blended into the raycast's colour) do not.
#pragma once

#include <cstdint>
#include <optional>

#include "shared/geometry_params.h"

namespace voltra::render {

// What one frame does with the image of arrived splats, in records of the splat list.
struct ArrivedPlan {
  bool use = false;       // the frame's layer starts as the image (else the splats draw alone)
  bool clear = false;     // the image starts anew (the camera or the splats changed)
  uint64_t first = 0;     // the image holds records [first, end) after the frame,
  uint64_t drawFrom = 0;  // of which [drawFrom, end) are drawn into it this frame
  uint64_t end = 0;
  uint64_t reused() const { return use ? drawFrom - first : 0; }
};

class ArrivedSplats {
 public:
  // The frame's plan for the records [first, first + count) at their destinations, seen
  // with `params`; what the image holds afterwards is remembered for the next frame.
  ArrivedPlan plan(const shader::GeometryParams& params, uint64_t first, uint64_t count);
  // New splats, destinations or colours: the image holds nothing that can be reused.
  void invalidate() { params_.reset(); }

 private:
  std::optional<shader::GeometryParams> params_;  // the frame the image was drawn for
  uint64_t first_ = 0;
  uint64_t end_ = 0;
};

}  // namespace voltra::render
