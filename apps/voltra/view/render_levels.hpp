// The renderers the viewer draws with: one per resolution level (the window's size divided
// by 1, 2, 3, 4, 6, 8), each built on first use, or ahead while the viewer is idle, from
// the same volume, the coarser ones under a splat budget (levelSplatBudget). A Renderer's
// image size has no change path, so each level is its own Renderer; the edits that have
// one (transfer function, window, step, early termination) reach every level through it,
// and any other edit (mode, shading, jitter, interpolation, light, the window's size, ...)
// drops the renderers, which the next frame of each level builds again.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "gpu/context.hpp"
#include "render/error_estimate.hpp"
#include "render/frame.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"
#include "view/change_paths.hpp"
#include "volume/volume.hpp"

namespace voltra::view {

// The level's image for a full image of `full` pixels: each side divided, rounded up.
glm::ivec2 levelSize(glm::ivec2 full, int divisor);

class RenderLevels {
 public:
  // `scene`: defaults resolved, early termination resolved; the full level's image is its image.
  RenderLevels(gpu::Context& context, const Volume& volume, Scene scene,
               std::vector<int> divisors = {1, 2, 3, 4, 6, 8});

  const Scene& scene() const { return scene_; }
  // New settings. The change paths are taken at once by the level drawn last (so that a
  // change it refuses throws here and leaves the settings as they were) and by the others
  // at their next frame. Settings without a change path drop the renderers, the level
  // drawn last built again at once (a refusal likewise throws and changes nothing).
  // Returns true where the renderers were dropped.
  bool update(const Scene& next);

  int count() const { return static_cast<int>(levels_.size()); }
  glm::ivec2 size(int level) const;
  bool built(int level) const { return levels_[level].renderer != nullptr; }
  // The coarsest level not built yet (the first an interaction would need), or -1.
  int nextUnbuilt() const;
  // Builds `level`'s renderer now; returns the milliseconds it took.
  double build(int level);
  // Renders level `level` (building it first where needed) with the scene's settings.
  render::Frame render(int level, const CameraSettings& camera, uint32_t jitterSeed);
  // Milliseconds the last render() spent building its renderer (0 when it existed).
  double lastBuildMs() const { return lastBuildMs_; }
  // The error estimate (render/error_estimate.hpp) of `frame`, level 0's full-quality render
  // with `camera` at the scene's jitter seed, as the window's 8 bits show it. Renders several
  // frames more at full size (seconds on lavapipe); the renderer's settings are restored.
  render::ErrorEstimate estimateError(const render::Frame& frame, const CameraSettings& camera);
  // The transition's settings as a built renderer resolved them (every level has the same:
  // they depend on the scene and the volume, not the image size); null where no level is
  // built, the scene has no animation or it animates no voxel.
  const anim::TransitionSettings* transitionSettings() const;

 private:
  struct Level {
    int divisor = 1;
    std::unique_ptr<render::Renderer> renderer;
  };
  void applyChangePaths(render::Renderer& renderer) const;
  std::unique_ptr<render::Renderer> makeRenderer(int level) const;

  gpu::Context& context_;
  const Volume& volume_;
  Scene scene_;
  std::vector<Level> levels_;
  int lastLevel_ = 0;
  double lastBuildMs_ = 0.0;
};

}  // namespace voltra::view
