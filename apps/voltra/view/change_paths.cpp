#include "view/change_paths.hpp"

#include "scene/scene_json.hpp"

namespace voltra::view {

bool sameExceptChangePaths(const Scene& a, const Scene& b) {
  Scene aligned = a;
  aligned.transferFunction = b.transferFunction;
  aligned.window = b.window;
  aligned.step = b.step;
  aligned.earlyTermination = b.earlyTermination;
  aligned.earlyTerminationAuto = b.earlyTerminationAuto;
  aligned.camera = b.camera;
  aligned.jitterSeed = b.jitterSeed;
  if (aligned.animation && b.animation) aligned.animation->k = b.animation->k;
  return sceneToJson(aligned) == sceneToJson(b);
}

}  // namespace voltra::view
