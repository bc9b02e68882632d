#include "render/error_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <list>

#include "core/error.hpp"
#include "core/stopwatch.hpp"

namespace voltra::render {
namespace {

// Another jitter seed: the golden-ratio increment, far from any seed a scene would pick next.
constexpr uint32_t kOtherSeed = 0x9e3779b9u;

// Puts the renderer back at the settings it had, whatever the estimate changed, also when
// a render throws half-way.
class RestoreSettings {
 public:
  explicit RestoreSettings(Renderer& renderer) : renderer_(renderer), scene_(renderer.scene()) {}
  ~RestoreSettings() {
    const Scene& now = renderer_.scene();
    if (now.lutSize != scene_.lutSize || now.preintegrationSize != scene_.preintegrationSize)
      renderer_.setTableSizes(scene_.lutSize, scene_.preintegrationSize);
    if (now.step != scene_.step) renderer_.setStep(scene_.step);
    renderer_.setJitterSeed(scene_.jitterSeed);
    if (now.earlyTermination != scene_.earlyTermination) renderer_.setEarlyTermination(scene_.earlyTermination);
    if (now.splats.budget != scene_.splats.budget) renderer_.setSplatBudget(scene_.splats.budget);
  }
  const Scene& scene() const { return scene_; }

 private:
  Renderer& renderer_;
  const Scene scene_;
};

// The other resolution of a table of `size` entries: twice, or half at the largest.
int otherTableSize(int size, int largest) { return 2 * size <= largest ? 2 * size : size / 2; }

}  // namespace

const SourceEstimate* ErrorEstimate::source(std::string_view name) const {
  for (const SourceEstimate& s : sources) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

double stepErrorFactor() { return 1.0 / std::sqrt(1.0 + std::pow(2.0, -2.0 * kStepOrder)); }

bool anyRayTerminated(const Frame& frame) {
  for (std::size_t i = 0; i < frame.rayInfo.size(); i += 4) {
    if (std::isfinite(frame.rayInfo[i])) return true;
  }
  return false;
}

ErrorEstimate estimateError(Renderer& renderer, const Frame& frame, const CameraSettings& camera,
                            OutputPrecision output) {
  Stopwatch time;
  ErrorEstimate estimate;
  std::list<ErrorTerm> signedTerms;  // stable addresses for combinedSize
  std::optional<ErrorTerm> noise;
  ErrorSize independent;  // the jittered step term, known by its size only
  {
    RestoreSettings restore(renderer);
    const Scene& scene = restore.scene();
    const auto render = [&](SourceEstimate& source) {
      Stopwatch renderTime;
      Frame other = renderer.render(camera);
      if (other.rgba.size() != frame.rgba.size()) fail("estimateError: frames of different sizes");
      source.extraGpuMs += other.gpuMs;
      source.extraMs += renderTime.elapsedMs();
      return other;
    };
    const auto add = [&](SourceEstimate source, ErrorTerm term) {
      source.size = sizeOf(term);
      signedTerms.push_back(std::move(term));
      estimate.sources.push_back(std::move(source));
    };

    // The frame with its rays continued to the end: every other source is measured on it,
    // so that the terms do not count the terminated light twice.
    std::vector<float> continued = frame.rgba;
    if (scene.mode == BlendMode::kComposite && scene.earlyTermination) {
      SourceEstimate source{.name = "early_termination"};
      if (anyRayTerminated(frame)) {
        renderer.setEarlyTermination(std::nullopt);
        continued = render(source).rgba;
        source.how =
            "the frame minus the same rays continued past the threshold (termination off): the light it "
            "dropped, at this step";
      } else {
        source.how = "no ray reached the threshold";
      }
      add(std::move(source), scaledDifference(frame.rgba, continued, 1.0));
    }

    // The splats a budget leaves out, exactly: the frame with all of them, rays continued.
    if (scene.hasSplats() && scene.splats.budget) {
      SourceEstimate source{.name = "splat_budget"};
      renderer.setSplatBudget(std::nullopt);
      const Frame all = render(source);
      renderer.setSplatBudget(scene.splats.budget);
      source.how = concat("exact: the frame minus the same frame with every splat drawn (budget ", *scene.splats.budget,
                          " off), rays continued");
      add(std::move(source), scaledDifference(continued, all.rgba, 1.0));
    }

    // Jitter's noise, from another seed at this step; the step's term needs it below.
    std::optional<SourceEstimate> jitter;
    if (scene.jitter) {
      jitter = SourceEstimate{.name = "jitter"};
      renderer.setJitterSeed(scene.jitterSeed + kOtherSeed);
      const Frame other = render(*jitter);
      renderer.setJitterSeed(scene.jitterSeed);
      // Two independent draws differ by sqrt(2) times the noise of one.
      noise = scaledDifference(continued, other.rgba, 1.0 / std::sqrt(2.0));
      jitter->size = combinedSize({}, &*noise);
      jitter->how = "noise: |I(seed) - I(another seed)| / sqrt(2) at this step, rays continued; adds in quadrature";
    }

    SourceEstimate step{.name = "step"};
    estimate.step = 0.5 * scene.step;
    renderer.setStep(estimate.step);
    if (jitter) renderer.setJitterSeed(scene.jitterSeed + 2 * kOtherSeed);
    const Frame half = render(step);
    renderer.setJitterSeed(scene.jitterSeed);
    renderer.setStep(scene.step);
    const double factor = stepErrorFactor();
    ErrorTerm richardson = scaledDifference(continued, half.rgba, factor);
    if (!jitter) {
      step.how = "0.97 x (I(step) - I(step/2)), rays continued: order 2, the two steps' errors uncorrelated";
      add(std::move(step), std::move(richardson));
    } else {
      // With a third seed at half the step, mean |I - I(step/2)|^2 is the squared change of
      // the expected image plus the noise of both draws: the frame's noise is taken out,
      // the half step's (smaller) is left in. Known by its size only, it adds in quadrature.
      const ErrorSize raw = sizeOf(richardson);
      const double noiseRms = jitter->size.rmse;
      step.size = {std::sqrt(std::max(0.0, raw.rmse * raw.rmse - factor * factor * noiseRms * noiseRms)), raw.maxAbs};
      step.how =
          "on the expected image: 0.97 x |I(step) - I(step/2)| with another seed at the half step, the "
          "frame's noise taken out in quadrature";
      independent = step.size;
      estimate.sources.push_back(std::move(step));
    }

    if (!renderer.variant().exactTransfer) {
      SourceEstimate table{.name = "table"};
      const int size = otherTableSize(scene.lutSize, kMaxLutSize);
      renderer.setTableSizes(size, scene.preintegrationSize);
      const Frame other = render(table);
      renderer.setTableSizes(scene.lutSize, scene.preintegrationSize);
      table.how =
          concat("Richardson, order 2: the ", scene.lutSize, "-entry transfer table against ", size, " entries");
      add(std::move(table),
          scaledDifference(continued, other.rgba, richardsonFactor(double(size) / scene.lutSize, kTableOrder)));
    }

    if (scene.classification == Classification::kPreintegrated) {
      SourceEstimate table{.name = "preintegration_table"};
      const int size = otherTableSize(scene.preintegrationSize, kMaxPreintegrationSize);
      renderer.setTableSizes(scene.lutSize, size);
      const Frame other = render(table);
      renderer.setTableSizes(scene.lutSize, scene.preintegrationSize);
      table.how = concat("Richardson, order 2: the pre-integration table of ", scene.preintegrationSize,
                         " entries per axis against ", size);
      add(std::move(table), scaledDifference(continued, other.rgba,
                                             richardsonFactor(double(size) / scene.preintegrationSize, kTableOrder)));
    }

    if (jitter) estimate.sources.push_back(std::move(*jitter));
  }

  if (output != OutputPrecision::kFloat) {
    SourceEstimate rounding{.name = "output_rounding"};
    ErrorTerm term;
    term.reserve(frame.rgba.size() / 4 * 3);
    for (std::size_t i = 0; i < frame.rgba.size(); i += 4) {
      for (std::size_t c = 0; c < 3; ++c) term.push_back(writtenValue(frame.rgba[i + c], output) - frame.rgba[i + c]);
    }
    rounding.size = sizeOf(term);
    rounding.how = concat("exact: the image's values rounded to ", output == OutputPrecision::kEightBit ? 8 : 16,
                          " bits as written, minus the values rendered");
    signedTerms.push_back(std::move(term));
    estimate.sources.push_back(std::move(rounding));
  }

  std::vector<const ErrorTerm*> terms;
  for (const ErrorTerm& term : signedTerms) terms.push_back(&term);
  const ErrorSize total = combinedSize(terms, noise ? &*noise : nullptr, independent);
  estimate.rmse = total.rmse;
  estimate.maxAbs = total.maxAbs;
  for (const SourceEstimate& source : estimate.sources) estimate.extraGpuMs += source.extraGpuMs;
  estimate.extraMs = time.elapsedMs();
  return estimate;
}

}  // namespace voltra::render
