// The baked transfer function on the device: an RGBA32F image read with linear filtering
// (measured faster on lavapipe than a storage-buffer table with manual lerp): N x 1 for
// post- and pre-classification, N x N for pre-integration.
#pragma once

#include <memory>

#include "gpu/commands.hpp"
#include "gpu/context.hpp"
#include "gpu/image.hpp"
#include "volume/preintegration.hpp"
#include "volume/transfer_function.hpp"

namespace voltra::render {

class TransferTable {
 public:
  TransferTable(gpu::Context& context, gpu::CommandSubmitter& submitter, const TransferLut& lut);
  TransferTable(gpu::Context& context, gpu::CommandSubmitter& submitter, const PreintegrationTable& table);
  // Same size as at construction.
  void update(const TransferLut& lut) { upload(lut.rgba); }
  void update(const PreintegrationTable& table) { upload(table.rgba); }
  const gpu::Image& image() const { return image_; }

 private:
  TransferTable(gpu::Context& context, gpu::CommandSubmitter& submitter, uint32_t width, uint32_t height);
  void upload(const std::vector<float>& rgba);

  gpu::Context& context_;
  gpu::CommandSubmitter& submitter_;
  gpu::Image image_;
  bool written_ = false;
};

}  // namespace voltra::render
