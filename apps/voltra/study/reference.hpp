// The converged reference a study measures against, one per distinct reference scene.
// A reference scene is the configured scene with the method's knobs set to the model's
// ground truth: a fine step (1/32 voxel by default), no early termination, no jitter,
// the exact piecewise-linear transfer function (volume/transfer_ramps.hpp; the largest
// table, 16384 entries, where the model cannot evaluate it exactly), and by default trilinear post-classification, the
// continuous model voltra discretises, so nearest and pre-classification show their bias against it. Bricking, tiles
// and skipping do not change the image and are reset to their defaults. CPU references come from the double-precision
// renderer; a GPU reference is the GPU at the fine step, checked once against the CPU on a downscaled image. Either is
// checked for convergence against half its step on that downscaled image. References are cached in the study folder as
// reference-KEY.exr + reference-KEY.json, KEY a hash of every setting that shapes the image, so a rerun skips them.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gpu/context.hpp"
#include "scene/scene.hpp"
#include "volume/volume.hpp"

namespace voltra::app {

enum class ReferenceKind { kCpu, kGpu };
enum class ReferenceModel { kTrilinearPost, kAsConfigured };

inline constexpr double kDefaultReferenceStep = 1.0 / 32.0;
inline constexpr int kReferenceLutSize = 16384;
// The downscaled image of the convergence and GPU checks is at most this wide and high.
inline constexpr int kCheckImageSize = 64;

struct ReferenceOptions {
  ReferenceKind kind = ReferenceKind::kCpu;
  double step = kDefaultReferenceStep;
  ReferenceModel model = ReferenceModel::kTrilinearPost;
  std::filesystem::path directory;  // where references are cached
};

// CPU up to 256 x 256 pixels, GPU beyond (the CPU reference costs minutes there).
ReferenceKind defaultReferenceKind(const Scene& scene);
std::string referenceKindName(ReferenceKind kind);
std::string referenceModelName(ReferenceModel model);
// "1/32" for unit fractions, else the number.
std::string stepText(double step);

// `configured` has its defaults resolved.
Scene referenceScene(const Scene& configured, const ReferenceOptions& options);
// 16 hex digits over the reference scene's settings, the reference kind and model, and
// the volume file's size and modification time.
std::string referenceKey(const Scene& reference, const ReferenceOptions& options);
// The same image at most kCheckImageSize pixels on a side, the view unchanged.
Scene downscaledScene(const Scene& scene);

struct Reference {
  std::string key;
  int width = 0;
  int height = 0;
  std::vector<float> rgba;  // premultiplied RGBA, over the background
  nlohmann::json record;    // what it is, how it was made, its checks
  bool fromCache = false;
};

class ReferenceStore {
 public:
  ReferenceStore(gpu::Context& context, const Volume& volume, ReferenceOptions options);

  // The reference of `configured`: from memory, the cache, or rendered now (with a note
  // on stderr, since a CPU reference takes a while).
  const Reference& referenceFor(const Scene& configured);
  // Every reference made or loaded so far, in key order.
  std::vector<const Reference*> all() const;

 private:
  std::unique_ptr<Reference> load(const std::string& key) const;
  std::unique_ptr<Reference> compute(const Scene& reference, const std::string& key);
  std::vector<float> render(const Scene& scene, ReferenceKind kind);

  gpu::Context& context_;
  const Volume& volume_;
  ReferenceOptions options_;
  std::map<std::string, std::unique_ptr<Reference>> references_;
};

}  // namespace voltra::app
