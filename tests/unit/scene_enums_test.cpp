// The enumerations' name tables: every name parses back to its value, the parser and the
// report writer use the same names, and an unknown name's error lists the valid ones.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "scene/scene_enums.hpp"
#include "scene/scene_json.hpp"

namespace voltra {
namespace {

using nlohmann::json;

template <typename Enum>
void expectRoundTrip() {
  for (const auto& entry : enumTable<Enum>()) {
    EXPECT_EQ(valueNamed<Enum>(entry.name), entry.value) << entry.name;
    EXPECT_EQ(nameOf(entry.value), entry.name);
  }
  EXPECT_FALSE(valueNamed<Enum>("no such name").has_value());
}

TEST(SceneEnums, EveryNameParsesBackToItsValue) {
  expectRoundTrip<BlendMode>();
  expectRoundTrip<Interpolation>();
  expectRoundTrip<Classification>();
  expectRoundTrip<GradientMethod>();
  expectRoundTrip<Projection>();
  expectRoundTrip<LightType>();
  expectRoundTrip<TransferEvaluation>();
  expectRoundTrip<ValueAtlas>();
  expectRoundTrip<AtlasSlots>();
}

// Every value of every enumerated key survives the report's JSON and the parser.
TEST(SceneEnums, ReportedSettingsParseToTheSameValues) {
  const json base = json::parse(R"({"volume": {"generate": "sphere", "size": [8, 8, 8]}})");
  for (const auto& mode : enumTable<BlendMode>()) {
    for (const auto& classification : enumTable<Classification>()) {
      json document = base;
      document["mode"] = std::string(mode.name);
      document["classification"] = std::string(classification.name);
      const Scene scene = parseScene(document, ".");
      const Scene again = parseScene(sceneToJson(scene), ".");
      EXPECT_EQ(again.mode, mode.value);
      EXPECT_EQ(again.classification, classification.value);
    }
  }
  for (const auto& light : enumTable<LightType>()) {
    json document = base;
    document["light"] = {{"type", std::string(light.name)}};
    EXPECT_EQ(parseScene(sceneToJson(parseScene(document, ".")), ".").light.type, light.value);
  }
}

TEST(SceneEnums, AnUnknownNameListsTheValidOnes) {
  json document = json::parse(R"({"volume": {"generate": "sphere", "size": [8, 8, 8]}, "atlas_slots": "per_voxel"})");
  try {
    parseScene(document, ".");
    FAIL() << "accepted an unknown atlas_slots";
  } catch (const Error& error) {
    EXPECT_EQ(std::string(error.what()),
              "atlas_slots: \"per_voxel\" is not one of \"auto\", \"per_brick\", \"whole_volume\"");
  }
}

}  // namespace
}  // namespace voltra
