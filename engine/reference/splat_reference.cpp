#include "reference/splat_reference.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>

#include "reference/hash.hpp"
#include "reference/projection.hpp"
#include "reference/sampling.hpp"
#include "reference/shading.hpp"
#include "scene/ray_geometry.hpp"
#include "volume/bricking.hpp"
#include "volume/transfer_function.hpp"

namespace voltra::reference {
namespace {

constexpr double kSigma = 1.0 / 6.0;
// Mirrors kZeroGradient in shaders/lib/gradient.glsl.
constexpr double kZeroGradient = 1e-7;

// splats.budget: of N > B splatted voxels, those whose index hashes (top 24 bits) below
// round(B / N * 2^24) are drawn, each with the opacity of 2^24 / threshold voxels together.
struct BudgetSubset {
  double threshold = 16777216.0;
  double exponent = 1.0;
  bool keeps(std::size_t voxel) const { return double(pcgHash(uint32_t(voxel)) >> 8u) < threshold; }
  double opacity(double a) const { return 1.0 - std::pow(1.0 - a, exponent); }
};

BudgetSubset budgetSubset(std::optional<int> budget, std::size_t splatted) {
  if (!budget || splatted <= std::size_t(*budget)) return {};
  const double threshold = std::clamp(std::round(double(*budget) / double(splatted) * 16777216.0), 1.0, 16777215.0);
  return {.threshold = threshold, .exponent = 16777216.0 / threshold};
}

double sizeFactor(SplatKernel kernel) { return kernel == SplatKernel::kGaussian ? 2.5 : 1.0; }

// Calls `fragment(x, y, pointCoord)` for each pixel whose centre lies inside the splat's square.
void rasterizePoint(const ReferenceSplat& splat, int width, int height,
                    const std::function<void(int, int, glm::dvec2)>& fragment) {
  const double half = 0.5 * splat.size;
  const int x0 = std::max(0, int(std::floor(splat.pixel.x - half - 0.5)));
  const int x1 = std::min(width - 1, int(std::ceil(splat.pixel.x + half - 0.5)));
  const int y0 = std::max(0, int(std::floor(splat.pixel.y - half - 0.5)));
  const int y1 = std::min(height - 1, int(std::ceil(splat.pixel.y + half - 0.5)));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const glm::dvec2 centre(x + 0.5, y + 0.5);
      const glm::dvec2 offset = centre - splat.pixel;
      if (std::abs(offset.x) >= half || std::abs(offset.y) >= half) continue;
      fragment(x, y, offset / splat.size + 0.5);
    }
  }
}

double footprint(SplatKernel kernel, glm::dvec2 pointCoord) {
  return kernel == SplatKernel::kGaussian ? gaussianFootprint(pointCoord) : 1.0;
}

// The splats in the order they blend: index order, or back to front (ties in index order).
std::vector<ReferenceSplat> inBlendOrder(std::vector<ReferenceSplat> splats, SplatBlend blend) {
  if (blend == SplatBlend::kSorted) {
    std::stable_sort(splats.begin(), splats.end(),
                     [](const ReferenceSplat& a, const ReferenceSplat& b) { return a.depth > b.depth; });
  }
  return splats;
}

}  // namespace

double splatPointSize(double projectedVoxelPixels, double scale, const PointRules& rules) {
  const double size = std::clamp(scale * projectedVoxelPixels, rules.minimum, rules.maximum);
  return std::clamp(std::round(size / rules.granularity) * rules.granularity, rules.minimum, rules.maximum);
}

double gaussianFootprint(glm::dvec2 pointCoord) {
  const glm::dvec2 d = pointCoord - 0.5;
  const double r2 = glm::dot(d, d);
  if (r2 > 0.25) return 0.0;
  const double edge = std::exp(-0.125 / (kSigma * kSigma));
  return (std::exp(-r2 / (2.0 * kSigma * kSigma)) - edge) / (1.0 - edge);
}

std::vector<ReferenceSplat> referenceSplats(const Scene& scene, const Volume& volume, const CameraSettings& camera,
                                            const PointRules& rules) {
  std::vector<ReferenceSplat> splats;
  if (!scene.hasSplats()) return splats;
  const RayGeometry geometry = makeRayGeometry(scene, volume, camera);
  const ViewFrame& frame = geometry.frame;
  const glm::ivec2 image(scene.image.width, scene.image.height);
  const VolumeSampler sampler(volume, Interpolation::kNearest, GradientMethod::kStored);
  const TransferLut lut = bakeTransferLut(scene.transferFunction, scene.lutSize, 1.0);
  const WindowMap window = makeWindowMap(volume, scene.window->x, scene.window->y);
  const glm::dmat3 a = volume.indexToWorld();
  const glm::ivec3 dims = volume.dims();
  glm::ivec3 end = dims;
  if (scene.renderMode == RenderMode::kHybrid) end[int(scene.hybrid.axis)] = scene.hybrid.index;
  const double scale = sizeFactor(scene.splats.kernel) * scene.splats.size;
  struct Splatted {
    glm::ivec3 index;
    glm::dvec4 classified;
  };
  std::vector<Splatted> splatted;
  for (int z = 0; z < end.z; ++z) {
    for (int y = 0; y < end.y; ++y) {
      for (int x = 0; x < end.x; ++x) {
        const glm::dvec4 classified = lut.lookup(window.apply(sampler.voxel({x, y, z})));
        if (classified.a > 0.0) splatted.push_back({{x, y, z}, classified});
      }
    }
  }
  const BudgetSubset subset = budgetSubset(scene.splats.budget, splatted.size());
  for (const auto& [i, lookedUp] : splatted) {
    const std::size_t voxel = std::size_t(i.x) + std::size_t(dims.x) * (std::size_t(i.y) + std::size_t(dims.y) * i.z);
    if (!subset.keeps(voxel)) continue;
    glm::dvec4 classified = lookedUp;
    classified.a = subset.opacity(classified.a);
    const glm::dvec3 world = volume.origin + a * (glm::dvec3(i) + 0.5);
    const ProjectedPoint projected = projectPoint(world, frame, image);
    if (!projected.inside) continue;
    glm::dvec3 color(classified);
    if (scene.shading.enabled) {
      const glm::dvec3 view = frame.perspective ? glm::normalize(frame.eye - world) : -frame.forward;
      const glm::dvec3 light = scene.light.type == LightType::kHeadlight ? view : scene.light.direction;
      const glm::dvec3 g = sampler.voxelGradient(i);
      color = shadeColor(color, blinnPhongTerms(geometry.gradientToWorld * g, glm::length(g) > kZeroGradient, view,
                                                light, scene.shading));
    }
    const double unrounded = scale * projected.pixelsPerWorldUnit * volume.voxelUnit();
    splats.push_back({.voxel = voxel,
                      .pixel = projected.pixel,
                      .size = splatPointSize(projected.pixelsPerWorldUnit * volume.voxelUnit(), scale, rules),
                      .unroundedSize = unrounded,
                      .depth = projected.depth,
                      .color = glm::dvec4(color * classified.a, classified.a)});
  }
  return splats;
}

double rasterizationClearance(const Scene& scene, const std::vector<ReferenceSplat>& splats, const PointRules& rules) {
  double clearance = std::numeric_limits<double>::infinity();
  if (scene.splats.kernel != SplatKernel::kFlat) return clearance;
  for (const ReferenceSplat& splat : splats) {
    if (splat.unroundedSize > rules.minimum && splat.unroundedSize < rules.maximum) {
      const double steps = splat.unroundedSize / rules.granularity;
      clearance = std::min(clearance, std::abs(steps - std::floor(steps) - 0.5) * rules.granularity);
    }
    for (int axis = 0; axis < 2; ++axis) {
      for (double edge : {splat.pixel[axis] - 0.5 * splat.size, splat.pixel[axis] + 0.5 * splat.size}) {
        clearance = std::min(clearance, std::abs(edge - 0.5 - std::round(edge - 0.5)));
      }
    }
  }
  return clearance;
}

LayerImage renderSplatLayer(const Scene& scene, const Volume& volume, const CameraSettings& camera,
                            const PointRules& rules) {
  LayerImage layer(scene.image.width, scene.image.height);
  const bool oit = scene.splats.blend == SplatBlend::kWeightedOit;
  std::vector<glm::dvec4> accumulated(layer.color.size(), glm::dvec4(0.0));
  std::vector<double> revealage(layer.color.size(), 1.0);
  const RayGeometry geometry = makeRayGeometry(scene, volume, camera);
  const glm::dvec3 centre = volume.origin + volume.indexToWorld() * (glm::dvec3(volume.dims()) * 0.5);
  const double depthScale = std::max(glm::length(centre - geometry.frame.eye), 1e-6);
  for (const ReferenceSplat& splat : inBlendOrder(referenceSplats(scene, volume, camera, rules), scene.splats.blend)) {
    rasterizePoint(splat, layer.width, layer.height, [&](int x, int y, glm::dvec2 pointCoord) {
      const double g = footprint(scene.splats.kernel, pointCoord);
      if (!(g > 0.0)) return;
      const glm::dvec4 c = splat.color * g;
      const std::size_t i = layer.index(x, y);
      layer.moments[i] += glm::dvec2(c.a * splat.depth, c.a);
      if (oit) {
        accumulated[i] += c * oitWeight(splat.depth, depthScale, c.a);
        revealage[i] *= 1.0 - c.a;
      } else {
        layer.color[i] = c + (1.0 - c.a) * layer.color[i];
      }
    });
  }
  if (oit) {
    for (std::size_t i = 0; i < layer.color.size(); ++i) {
      layer.color[i] =
          accumulated[i].a > 0.0 || revealage[i] < 1.0 ? resolveOit(accumulated[i], revealage[i]) : glm::dvec4(0.0);
    }
  }
  return layer;
}

void drawSplatsOver(const Scene& scene, const Volume& volume, const CameraSettings& camera, const PointRules& rules,
                    std::vector<glm::dvec4>& image, const std::vector<double>& depth) {
  const int width = scene.image.width, height = scene.image.height;
  for (const ReferenceSplat& splat : inBlendOrder(referenceSplats(scene, volume, camera, rules), scene.splats.blend)) {
    rasterizePoint(splat, width, height, [&](int x, int y, glm::dvec2 pointCoord) {
      const double g = footprint(scene.splats.kernel, pointCoord);
      const std::size_t i = std::size_t(y) * width + x;
      if (!(g > 0.0) || splat.depth > depth[i]) return;
      const glm::dvec4 c = splat.color * g;
      image[i] = c + (1.0 - c.a) * image[i];
    });
  }
}

}  // namespace voltra::reference
