// The raycaster's parameter block has one layout: C++'s offsets (glm types, tightly packed)
// equal the offsets glslang gives the shader's scalar-layout block, member by member, and
// every member the shader declares is one C++ lists here.
#include <cstddef>
#include <fstream>
#include <map>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "shared/raycast_params.h"

namespace voltra {
namespace {

using shader::AlphaRamp;
using shader::ColorRamp;
using shader::RaycastParams;

#define MEMBER(name) \
  { #name, offsetof(RaycastParams, name) }

// Every top-level member of RaycastParams, in declaration order.
const std::map<std::string, std::size_t> kMembers = {
    MEMBER(rayOrigin),
    MEMBER(originShift),
    MEMBER(forward),
    MEMBER(right),
    MEMBER(up),
    MEMBER(shiftedForward),
    MEMBER(shiftedRight),
    MEMBER(shiftedUp),
    MEMBER(forwardWorld),
    MEMBER(rightWorld),
    MEMBER(upWorld),
    MEMBER(pixelPitch),
    MEMBER(imageCentre),
    MEMBER(imageSize),
    MEMBER(tileCount),
    MEMBER(volumeDims),
    MEMBER(brickSize),
    MEMBER(brickGrid),
    MEMBER(apron),
    MEMBER(atlasSlotExtent),
    MEMBER(inverseAtlasSize),
    MEMBER(cropLo),
    MEMBER(cropHi),
    MEMBER(keptValues),
    MEMBER(selectedValues),
    MEMBER(keepAxis),
    MEMBER(selectionOrigin),
    MEMBER(selectionInverseExtent),
    MEMBER(highlightOrigin),
    MEMBER(highlightInverseExtent),
    MEMBER(highlightColor),
    MEMBER(highlightStrength),
    MEMBER(stepWorld),
    MEMBER(voxelUnit),
    MEMBER(earlyTermination),
    MEMBER(jitterSeed),
    MEMBER(windowScale),
    MEMBER(windowLo),
    MEMBER(isoValue),
    MEMBER(transferCoordinates),
    MEMBER(preintegrationCoordinates),
    MEMBER(gradientOpacityScale),
    MEMBER(gradientScale),
    MEMBER(gradientBias),
    MEMBER(gradientToWorld),
    MEMBER(lightWorld),
    MEMBER(ambient),
    MEMBER(diffuse),
    MEMBER(specular),
    MEMBER(shininess),
    MEMBER(background),
    MEMBER(transferBase),
};
#undef MEMBER

std::size_t rampOffset(const std::string& array, int index, const std::string& field) {
  if (array == "alphaRamps") {
    const std::map<std::string, std::size_t> fields = {{"start", offsetof(AlphaRamp, start)},
                                                       {"rate", offsetof(AlphaRamp, rate)},
                                                       {"bias", offsetof(AlphaRamp, bias)},
                                                       {"delta", offsetof(AlphaRamp, delta)}};
    return offsetof(RaycastParams, alphaRamps) + index * sizeof(AlphaRamp) + fields.at(field);
  }
  const std::map<std::string, std::size_t> fields = {{"start", offsetof(ColorRamp, start)},
                                                     {"rate", offsetof(ColorRamp, rate)},
                                                     {"bias", offsetof(ColorRamp, bias)},
                                                     {"delta", offsetof(ColorRamp, delta)}};
  return offsetof(RaycastParams, colorRamps) + index * sizeof(ColorRamp) + fields.at(field);
}

TEST(RaycastParamsLayout, CppOffsetsAreTheShadersOffsets) {
  std::ifstream in(VOLTRA_RAYCAST_REFLECTION);
  ASSERT_TRUE(in) << "cannot read " << VOLTRA_RAYCAST_REFLECTION;
  const std::regex member(R"(^params\.(\w+): offset (\d+),)");
  const std::regex ramp(R"(^params\.(alphaRamps|colorRamps)\[(\d+)\]\.(\w+): offset (\d+),)");
  const std::regex block(R"(^Params: .* size (\d+),)");
  std::map<std::string, std::size_t> seen;
  int ramps = 0;
  std::size_t blockSize = 0;
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_search(line, m, ramp)) {
      EXPECT_EQ(std::stoul(m[4]), rampOffset(m[1], std::stoi(m[2]), m[3])) << line;
      ++ramps;
    } else if (std::regex_search(line, m, member)) {
      seen[m[1]] = std::stoul(m[2]);
    } else if (std::regex_search(line, m, block)) {
      blockSize = std::stoul(m[1]);
    }
  }
  EXPECT_EQ(seen, kMembers) << "names or offsets differ between the shader and C++";
  EXPECT_EQ(ramps, 2 * shader::kMaxRamps * 4) << "every field of every ramp";
  EXPECT_EQ(blockSize, sizeof(RaycastParams));
}

}  // namespace
}  // namespace voltra
