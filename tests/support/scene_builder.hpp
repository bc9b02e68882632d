// Test scenes from JSON snippets, through the same parser users go through.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "io/volume_source.hpp"
#include "scene/scene.hpp"

namespace voltra::test {

struct TestScene {
  Scene scene;
  io::LoadedVolume volume;
};

// `document` is merged over a small default scene (64x64 image, sphere 32^3, ramp TF).
TestScene buildScene(const nlohmann::json& document);

// The shared datasets (../shared/data beside the repository).
std::string sharedDataPath(const std::string& relative);

}  // namespace voltra::test
