// What a rendered frame hands back: the image, the raycaster's per-pixel ray info, and
// the GPU time of each pass of the frame (timestamp queries), in the order they ran.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace voltra::render {

struct PassTime {
  std::string name;  // the pass's name(), e.g. "raycast"
  double ms = 0.0;
};

struct Frame {
  int width = 0;
  int height = 0;
  std::vector<float> rgba;     // premultiplied, over the background
  std::vector<float> rayInfo;  // per pixel: termination depth, samples taken, 0, 0
  double gpuMs = 0.0;          // the passes that make the image (read-back excluded)
  std::vector<PassTime> passes;
  uint64_t samples = 0;
  std::size_t tilesRun = 0;    // workgroups dispatched (tiles whose rays can meet the volume)
  std::size_t tilesTotal = 0;  // tiles of the image
  std::size_t splatsDrawn = 0;
  std::size_t splatsReused = 0;  // of those, arrived splats kept from the frames before, not drawn again
  // Points drawn for stacks of splats at rest in the histogram (each standing for some of those).
  std::size_t splatStacks = 0;
  std::size_t linesDrawn = 0;  // segments

  double passMs(const std::string& name) const {
    for (const PassTime& pass : passes) {
      if (pass.name == name) return pass.ms;
    }
    return 0.0;
  }
};

}  // namespace voltra::render
