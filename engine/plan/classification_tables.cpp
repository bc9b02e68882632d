#include "plan/classification_tables.hpp"

#include <cmath>

#include "core/error.hpp"

namespace voltra {

ClassificationTables bakeClassificationTables(const Scene& scene, const Volume& volume) {
  if (!scene.window) fail("the scene's window is not resolved (resolveDefaults comes first)");
  ClassificationTables tables;
  if (scene.classification == Classification::kPreintegrated) {
    tables.lut = bakeTransferLut(scene.transferFunction, scene.lutSize, 1.0);
    tables.preintegration = bakePreintegrationTable(tables.lut, scene.preintegrationSize, scene.step);
  } else {
    tables.lut = bakeTransferLut(scene.transferFunction, scene.lutSize, lutStepRatio(scene));
  }
  tables.ramps = exactTransfer(scene);
  if (tables.ramps) boundOpacityForSkipping(tables.lut, scene.transferFunction);
  tables.window = makeWindowMap(volume, scene.window->x, scene.window->y);
  if (scene.hasSplats()) tables.splatLut = bakeTransferLut(scene.transferFunction, scene.lutSize, 1.0);
  return tables;
}

SkipCriteria skipCriteria(const Scene& scene, const ClassificationTables& tables) {
  return {.rule = tables.preintegration ? SkipRule::kPreintegrated : skipRuleFor(scene.mode),
          .lut = &tables.lut,
          .preintegration = tables.preintegration ? &*tables.preintegration : nullptr,
          .window = tables.window,
          .iso = scene.iso};
}

int cellMargin(const Scene& scene) {
  return scene.classification == Classification::kPreintegrated ? 1 + int(std::ceil(scene.step)) : 1;
}

}  // namespace voltra
