#include "volume/generate.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace voltra {

const std::vector<std::string>& generatorNames() {
  static const std::vector<std::string> names{"sphere", "marschner-lobb", "ramp", "constant", "blobs"};
  return names;
}

double marschnerLobb(glm::dvec3 x) {
  constexpr double kAlpha = 0.25;
  constexpr double kFrequency = 6.0;
  const double pi = std::numbers::pi;
  const double r = std::sqrt(x.x * x.x + x.y * x.y);
  const double rho = std::cos(2.0 * pi * kFrequency * std::cos(pi * r / 2.0));
  return (1.0 - std::sin(pi * x.z / 2.0) + kAlpha * (1.0 + rho)) / (2.0 * (1.0 + kAlpha));
}

double sphereProfile(glm::dvec3 x) { return std::clamp(1.0 - glm::length(x) / 0.9, 0.0, 1.0); }

double blobsField(glm::dvec3 x) {
  struct Blob {
    glm::dvec3 centre;
    double sigma, amplitude;
  };
  static constexpr Blob kBlobs[] = {{{0.35, 0.20, -0.10}, 0.18, 1.00},
                                    {{-0.30, -0.25, 0.20}, 0.22, 0.85},
                                    {{0.05, -0.40, -0.35}, 0.12, 0.95},
                                    {{-0.15, 0.40, 0.35}, 0.15, 0.75},
                                    {{0.00, 0.00, 0.00}, 0.30, 0.55}};
  const double pi = std::numbers::pi;
  double v = 0.0;
  for (const Blob& blob : kBlobs) {
    const glm::dvec3 d = x - blob.centre;
    v += blob.amplitude * std::exp(-glm::dot(d, d) / (2.0 * blob.sigma * blob.sigma));
  }
  const double r = glm::length(x);
  v += 0.30 * std::exp(-std::pow((r - 0.82) / 0.035, 2.0));
  v += 0.18 * (1.0 + std::sin(3.0 * pi * x.x) * std::sin(2.0 * pi * x.y) * std::sin(2.5 * pi * x.z)) * 0.5;
  v += r < 0.97 ? 0.10 : 0.0;
  return v / 1.55;  // about [0, 1]; clamped below
}

Volume generateVolume(const std::string& name, glm::ivec3 size, double value, VoxelType type) {
  if (std::find(generatorNames().begin(), generatorNames().end(), name) == generatorNames().end()) {
    std::string known;
    for (const auto& n : generatorNames()) known += (known.empty() ? "" : ", ") + n;
    fail("unknown volume generator '", name, "' (known: ", known, ")");
  }
  Volume volume(size, type);
  const double scale = isInteger(type) ? (type == VoxelType::kUint8 ? 255.0 : 65535.0) : 1.0;
  const double offset = type == VoxelType::kInt16 ? -32768.0 : 0.0;
  auto fill = [&]<typename T>(std::span<T> voxels) {
#pragma omp parallel for
    for (int z = 0; z < size.z; ++z) {
      for (int y = 0; y < size.y; ++y) {
        for (int xi = 0; xi < size.x; ++xi) {
          const glm::dvec3 x = 2.0 * (glm::dvec3(xi, y, z) + 0.5) / glm::dvec3(size) - 1.0;
          double v = 0.0;
          if (name == "sphere")
            v = sphereProfile(x);
          else if (name == "marschner-lobb")
            v = marschnerLobb(x);
          else if (name == "ramp")
            v = (x.x + 1.0) / 2.0;
          else if (name == "constant")
            v = value;
          else
            v = std::clamp(blobsField(x), 0.0, 1.0);
          voxels[volume.index(xi, y, z)] = saturateTo<T>(v * scale + offset);
        }
      }
    }
  };
  switch (type) {
    case VoxelType::kUint8: fill(volume.as<uint8_t>()); break;
    case VoxelType::kUint16: fill(volume.as<uint16_t>()); break;
    case VoxelType::kInt16: fill(volume.as<int16_t>()); break;
    case VoxelType::kFloat32: fill(volume.as<float>()); break;
  }
  return volume;
}

}  // namespace voltra
