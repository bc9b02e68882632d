// The baked transfer function on the device: a 1D RGBA32F image read with linear
// filtering (measured faster on lavapipe than a storage-buffer table with manual lerp).
#pragma once

#include <memory>

#include "gpu/commands.hpp"
#include "gpu/context.hpp"
#include "gpu/image.hpp"
#include "volume/transfer_function.hpp"

namespace voltra::render {

class TransferTable {
 public:
  TransferTable(gpu::Context& context, gpu::CommandSubmitter& submitter, const TransferLut& lut);
  void update(const TransferLut& lut);  // same size
  const gpu::Image& image() const { return image_; }

 private:
  gpu::Context& context_;
  gpu::CommandSubmitter& submitter_;
  gpu::Image image_;
  bool written_ = false;
};

}  // namespace voltra::render
