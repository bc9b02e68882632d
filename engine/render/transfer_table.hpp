// The baked transfer function on the device: an RGBA32F image read with linear filtering
// (measured faster on lavapipe than a storage-buffer or shared-memory table with manual
// lerp): 1D with N entries for post- and pre-classification, 2D N x N for pre-integration.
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
  // A 1 x 1 2D table for the pre-integration binding of variants that never read it: the
  // shader declares that binding in every variant, so it must hold a valid image.
  static std::unique_ptr<TransferTable> placeholder2D(gpu::Context& context, gpu::CommandSubmitter& submitter);
  // Same size as at construction.
  void update(const TransferLut& lut) { upload(lut.rgba); }
  void update(const PreintegrationTable& table) { upload(table.rgba); }
  const gpu::Image& image() const { return image_; }

 private:
  TransferTable(gpu::Context& context, gpu::CommandSubmitter& submitter, vk::ImageType type, uint32_t width,
                uint32_t height);
  void upload(const std::vector<float>& rgba);

  gpu::Context& context_;
  gpu::CommandSubmitter& submitter_;
  gpu::Image image_;
  bool written_ = false;
};

}  // namespace voltra::render
