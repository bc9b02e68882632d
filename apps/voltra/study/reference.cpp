#include "study/reference.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "core/error.hpp"
#include "core/stopwatch.hpp"
#include "io/image_writer.hpp"
#include "reference/reference_renderer.hpp"
#include "render/renderer.hpp"
#include "scene/scene_json.hpp"
#include "study/image_error.hpp"
#include "study/image_file.hpp"
#include "study/text_file.hpp"

namespace voltra::app {
namespace {

// Bumped whenever what a reference means changes, so old caches are not reused.
constexpr const char* kCacheVersion = "voltra-study-reference-2";  // 2: exact transfer function

std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t hash = 1469598103934665603ull;
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  return hash;
}

std::vector<float> toFloats(const reference::ReferenceImage& image) {
  std::vector<float> rgba(image.rgba.size() * 4);
  for (std::size_t i = 0; i < image.rgba.size(); ++i) {
    for (int c = 0; c < 4; ++c) rgba[i * 4 + c] = float(image.rgba[i][c]);
  }
  return rgba;
}

nlohmann::json errorJson(const ImageError& error) {
  return {{"rmse", error.rmse}, {"rmse_rgb", error.rmseRgb}, {"max_abs", error.maxAbs}};
}

std::string describe(const Scene& reference, const ReferenceOptions& options) {
  return concat(
      options.kind == ReferenceKind::kCpu ? "CPU double-precision renderer" : "GPU renderer", ", step ",
      stepText(reference.step), " voxel, ",
      reference.interpolation == Interpolation::kNearest ? "nearest" : "trilinear", ", ",
      options.model == ReferenceModel::kTrilinearPost ? "post-classification" : "classification as configured",
      ", no early termination, no jitter, ",
      exactTransfer(reference) ? std::string("the exact transfer function (no table)")
                               : concat(reference.lutSize, "-entry transfer table"));
}

}  // namespace

ReferenceKind defaultReferenceKind(const Scene& scene) {
  return std::int64_t(scene.image.width) * scene.image.height <= 256 * 256 ? ReferenceKind::kCpu : ReferenceKind::kGpu;
}

std::string referenceKindName(ReferenceKind kind) { return kind == ReferenceKind::kCpu ? "cpu" : "gpu"; }

std::string referenceModelName(ReferenceModel model) {
  return model == ReferenceModel::kTrilinearPost ? "trilinear-post" : "as-configured";
}

std::string stepText(double step) {
  const double inverse = 1.0 / step;
  if (step < 1.0 && std::abs(inverse - std::round(inverse)) < 1e-9) return concat("1/", std::llround(inverse));
  return nlohmann::json(step).dump();
}

Scene referenceScene(const Scene& configured, const ReferenceOptions& options) {
  Scene scene = configured;
  const Scene defaults;
  scene.step = options.step;
  scene.jitter = false;
  scene.jitterSeed = 0;
  // Rays run to the end of the volume: the light a threshold drops is part of a method's error.
  scene.earlyTermination.reset();
  scene.earlyTerminationAuto = false;
  // The exact piecewise-linear function where the model allows it, else the finest table.
  scene.transferEvaluation = TransferEvaluation::kAuto;
  scene.lutSize = kReferenceLutSize;
  if (options.model == ReferenceModel::kTrilinearPost) {
    scene.interpolation = Interpolation::kTrilinear;
    scene.classification = Classification::kPost;
  }
  scene.brickSize = defaults.brickSize;
  scene.tile = defaults.tile;
  scene.emptySpaceSkipping = defaults.emptySpaceSkipping;
  return scene;
}

std::string referenceKey(const Scene& reference, const ReferenceOptions& options) {
  nlohmann::json identity = {{"version", kCacheVersion},
                             {"kind", referenceKindName(options.kind)},
                             {"model", referenceModelName(options.model)},
                             {"settings", sceneToJson(reference)}};
  if (!reference.volume.isGenerated()) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(reference.volume.file, ec);
    const auto time = std::filesystem::last_write_time(reference.volume.file, ec);
    identity["volume_bytes"] = ec ? 0 : size;
    identity["volume_mtime"] = ec ? 0 : std::int64_t(time.time_since_epoch().count());
  }
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(fnv1a(identity.dump())));
  return hex;
}

Scene downscaledScene(const Scene& scene) {
  Scene small = scene;
  const int longest = std::max(scene.image.width, scene.image.height);
  if (longest <= kCheckImageSize) return small;
  const double factor = double(kCheckImageSize) / longest;
  small.image.width = std::max(1, int(std::lround(scene.image.width * factor)));
  small.image.height = std::max(1, int(std::lround(scene.image.height * factor)));
  return small;
}

ReferenceStore::ReferenceStore(gpu::Context& context, const Volume& volume, ReferenceOptions options)
    : context_(context), volume_(volume), options_(std::move(options)) {}

const Reference& ReferenceStore::referenceFor(const Scene& configured) {
  const Scene reference = referenceScene(configured, options_);
  const std::string key = referenceKey(reference, options_);
  auto found = references_.find(key);
  if (found != references_.end()) return *found->second;
  std::unique_ptr<Reference> made = load(key);
  if (made) {
    std::fprintf(stderr, "reference %s: reused from %s\n", key.c_str(), made->record.value("file", "").c_str());
  } else {
    made = compute(reference, key);
  }
  return *(references_[key] = std::move(made));
}

std::vector<const Reference*> ReferenceStore::all() const {
  std::vector<const Reference*> out;
  for (const auto& [key, reference] : references_) out.push_back(reference.get());
  return out;
}

std::unique_ptr<Reference> ReferenceStore::load(const std::string& key) const {
  const auto recordPath = options_.directory / ("reference-" + key + ".json");
  const auto imagePath = options_.directory / ("reference-" + key + ".exr");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(recordPath, ec) || !std::filesystem::is_regular_file(imagePath, ec))
    return nullptr;
  try {
    auto reference = std::make_unique<Reference>();
    reference->record = nlohmann::json::parse(std::ifstream(recordPath));
    if (reference->record.value("key", "") != key || reference->record.value("version", "") != kCacheVersion)
      return nullptr;
    LoadedImage image = readImage(imagePath);
    if (image.channels != 4 || image.width != reference->record.value("width", -1) ||
        image.height != reference->record.value("height", -1)) {
      return nullptr;
    }
    reference->key = key;
    reference->width = image.width;
    reference->height = image.height;
    reference->rgba = std::move(image.pixels);
    reference->fromCache = true;
    return reference;
  } catch (const std::exception&) {
    return nullptr;  // a damaged cache entry is rendered again, not an error
  }
}

std::vector<float> ReferenceStore::render(const Scene& scene, ReferenceKind kind) {
  if (kind == ReferenceKind::kCpu) return toFloats(reference::renderReference(scene, volume_));
  render::Renderer renderer(context_, scene, volume_);
  return renderer.render().rgba;
}

std::unique_ptr<Reference> ReferenceStore::compute(const Scene& scene, const std::string& key) {
  const std::string description = describe(scene, options_);
  std::fprintf(stderr, "reference %s: %s, %dx%d ...\n", key.c_str(), description.c_str(), scene.image.width,
               scene.image.height);
  auto reference = std::make_unique<Reference>();
  reference->key = key;
  reference->width = scene.image.width;
  reference->height = scene.image.height;
  Stopwatch time;
  reference->rgba = render(scene, options_.kind);
  const double renderMs = time.elapsedMs();

  // Converged means: halving the step changes the image by much less than the errors
  // the study resolves. Checked on a downscaled image, where it is cheap.
  const Scene small = downscaledScene(scene);
  Scene smallFine = small;
  smallFine.step = 0.5 * small.step;
  const std::vector<float> coarse = render(small, options_.kind);
  const ImageError convergence = compareRgba(coarse, render(smallFine, options_.kind));
  std::fprintf(stderr, "reference %s: rendered in %.1f s; step %s vs %s on %dx%d: RMSE %.3g (RGB %.3g), max abs %.3g\n",
               key.c_str(), renderMs * 1e-3, stepText(small.step).c_str(), stepText(smallFine.step).c_str(),
               small.image.width, small.image.height, convergence.rmse, convergence.rmseRgb, convergence.maxAbs);

  const auto file = "reference-" + key + ".exr";
  reference->record = {{"version", kCacheVersion},
                       {"key", key},
                       {"kind", referenceKindName(options_.kind)},
                       {"model", referenceModelName(options_.model)},
                       {"description", description},
                       {"step", scene.step},
                       {"file", file},
                       {"width", scene.image.width},
                       {"height", scene.image.height},
                       {"render_ms", renderMs},
                       {"convergence_check",
                        {{"what", "the reference scene on a downscaled image, at the reference step and at half of it"},
                         {"width", small.image.width},
                         {"height", small.image.height},
                         {"step", small.step},
                         {"half_step", smallFine.step}}},
                       {"settings", sceneToJson(scene)}};
  reference->record["convergence_check"].update(errorJson(convergence));
  if (options_.kind == ReferenceKind::kGpu) {
    const ImageError check = compareRgba(coarse, render(small, ReferenceKind::kCpu));
    std::fprintf(stderr,
                 "reference %s: GPU vs CPU double precision at step %s on %dx%d: RMSE %.3g (RGB %.3g), max abs %.3g\n",
                 key.c_str(), stepText(small.step).c_str(), small.image.width, small.image.height, check.rmse,
                 check.rmseRgb, check.maxAbs);
    reference->record["gpu_vs_cpu_check"] = {{"what",
                                              "the GPU reference against the CPU double-precision renderer, "
                                              "same step, downscaled image"},
                                             {"width", small.image.width},
                                             {"height", small.image.height},
                                             {"step", small.step}};
    reference->record["gpu_vs_cpu_check"].update(errorJson(check));
  }
  io::writeImage(options_.directory / file, reference->width, reference->height, reference->rgba);
  writeTextFile(options_.directory / ("reference-" + key + ".json"), reference->record.dump(2) + "\n");
  return reference;
}

}  // namespace voltra::app
