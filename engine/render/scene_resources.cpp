#include "render/scene_resources.hpp"

namespace voltra::render {

SceneResources::SceneResources(gpu::Context& context, gpu::CommandSubmitter& submitter, const Volume& volume,
                               const ScenePlan& plan, const ClassificationTables& tables,
                               const Interpolation interpolation, const BrickPlan& occupancy)
    : context_(context),
      submitter_(submitter),
      volumeSampler_(
          context, interpolation == Interpolation::kNearest ? vk::Filter::eNearest : vk::Filter::eLinear,
          "volume sampler",
          plan.clampToBorder ? vk::SamplerAddressMode::eClampToBorder : vk::SamplerAddressMode::eClampToEdge),
      tableSampler_(context, vk::Filter::eLinear, "table sampler"),
      volume_(std::make_unique<DeviceVolume>(context, submitter, volume, plan.bricks, plan.encodings, occupancy,
                                             Preclassification{&tables.lut, tables.window})),
      transfer_(std::make_unique<TransferTable>(context, submitter, tables.lut)),
      preintegration_(tables.preintegration
                          ? std::make_unique<TransferTable>(context, submitter, *tables.preintegration)
                          : TransferTable::placeholder2D(context, submitter)) {}

void SceneResources::update(const ClassificationTables& tables, const BrickPlan& occupancy, bool refillClassified) {
  volume_->update(occupancy, Preclassification{&tables.lut, tables.window}, refillClassified);
  if (transfer_->image().extent().width == uint32_t(tables.lut.size)) {
    transfer_->update(tables.lut);
  } else {
    transfer_ = std::make_unique<TransferTable>(context_, submitter_, tables.lut);
  }
  if (!tables.preintegration) return;
  if (preintegration_->image().extent().width == uint32_t(tables.preintegration->size)) {
    preintegration_->update(*tables.preintegration);
  } else {
    preintegration_ = std::make_unique<TransferTable>(context_, submitter_, *tables.preintegration);
  }
}

}  // namespace voltra::render
