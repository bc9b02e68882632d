// A transition's neighbourhood trajectories generated on the device (shaders/
// trajectory_lines.comp): each curve of plan/transition_plan.hpp's sources evaluated at
// `segments` + 1 parameters by the splats' own lib/trajectory.glsl, written as the line
// pass's segments (two LineVertex each). Run once per transition model, not per frame.
#pragma once

#include <cstdint>

#include "gpu/buffer.hpp"
#include "gpu/commands.hpp"
#include "gpu/context.hpp"
#include "plan/transition_plan.hpp"

namespace voltra::render {

// The vertices the model's trajectories take: two per segment.
uint32_t trajectoryVertexCount(const TransitionModel& model);

// Writes them into `vertices` (a storage buffer) from vertex `firstVertex` on, and leaves
// them ready for the vertex input stage. Waits for the device.
void writeTrajectoryLines(gpu::Context& context, gpu::CommandSubmitter& submitter, const TransitionModel& model,
                          const gpu::Buffer& vertices, uint32_t firstVertex);

}  // namespace voltra::render
