// The barriers between a frame's passes, from what each pass declares it does with each
// image (FramePass::uses): a use waits for the image's last write and, if it writes, for
// every read since, with the narrow stages and accesses of both sides, and moves the image
// to the layout the use asks for (GENERAL but for the read-back's copy); a discarding use
// (a frame's first) starts from UNDEFINED.
#pragma once

#include <map>
#include <vector>

#include "gpu/commands.hpp"
#include "gpu/image.hpp"

namespace voltra::render {

struct ImageUse {
  const gpu::Image* image = nullptr;
  gpu::Access access;
  bool writes = false;
  bool discard = false;  // the contents before this use are not needed
  vk::ImageLayout layout = vk::ImageLayout::eGeneral;
};

class ImageHazards {
 public:
  // Records the barriers that order `uses` after the images' earlier uses.
  void order(const vk::raii::CommandBuffer& cmd, const std::vector<ImageUse>& uses);
  // The images were used outside the frames (a pipeline's warm-up dispatch): the next use of
  // each waits for every stage voltra uses.
  void forget() { states_.clear(); }

 private:
  struct State {
    gpu::Access lastWrite;
    gpu::Access readsSince;
    vk::ImageLayout layout = vk::ImageLayout::eUndefined;
  };
  std::map<VkImage, State> states_;
};

}  // namespace voltra::render
