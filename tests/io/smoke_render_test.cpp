// A scene that names only the file renders something useful on every dataset: defaults
// from the data (window, transfer function, shading, camera framing), 32 x 32 pixels,
// finite, with content that fills the frame, and the Vulkan validation layers silent
// (GpuTest fails on any message).
#include <algorithm>
#include <cmath>
#include <ostream>

#include "io/volume_source.hpp"
#include "render/renderer.hpp"
#include "scene/scene_json.hpp"
#include "support/gpu_fixture.hpp"
#include "support/scene_builder.hpp"

namespace voltra::test {
namespace {

struct Dataset {
  const char* file;
  // Whether the default composite is shaded: scans, CTs and labels have surfaces; the
  // simulations nucleon and hydrogen are smooth fields (docs/scene.md, "Defaults from the data").
  bool shaded;
};

// What gtest prints for the parameter (and ctest shows in the test's name).
void PrintTo(const Dataset& dataset, std::ostream* out) { *out << dataset.file; }

class SmokeRender : public GpuTest, public ::testing::WithParamInterface<Dataset> {};

TEST_P(SmokeRender, FileOnlySceneGivesAPicture) {
  Scene scene = parseScene(
      {{"volume", {{"file", sharedDataPath(GetParam().file)}}}, {"image", {{"width", 32}, {"height", 32}}}}, "/");
  io::LoadedVolume loaded = io::loadVolume(scene.volume);
  io::adoptFileDefaults(scene.volume, loaded);
  resolveDefaults(scene, loaded.volume);
  EXPECT_EQ(scene.shading.enabled, GetParam().shaded) << GetParam().file;
  render::Renderer renderer(context(), scene, loaded.volume);
  const render::Frame frame = renderer.render();
  ASSERT_EQ(frame.rgba.size(), 32u * 32u * 4u);
  int lit = 0;
  glm::ivec2 lo(32), hi(-1);
  for (std::size_t i = 0; i < frame.rgba.size(); i += 4) {
    for (int c = 0; c < 4; ++c) ASSERT_TRUE(std::isfinite(frame.rgba[i + c])) << "pixel " << i / 4;
    if (frame.rgba[i] + frame.rgba[i + 1] + frame.rgba[i + 2] > 0.03) {
      ++lit;
      const glm::ivec2 p(int(i / 4 % 32), int(i / 4 / 32));
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  }
  // The volume is framed: some pixels show it, and it does not fill every pixel.
  EXPECT_GT(lit, 20) << GetParam().file;
  EXPECT_LT(lit, 32 * 32) << GetParam().file;
  // The camera frames what shows, not the box: the object spans at least half the frame
  // (77 to 95% on these datasets, 58% for hydrogen's faint cloud; the whole box's bounding
  // sphere left brainmask.mgz's brain 29%).
  EXPECT_GE(std::max(hi.x - lo.x, hi.y - lo.y) + 1, 16) << GetParam().file;
}

std::string name(const ::testing::TestParamInfo<Dataset>& info) {
  std::string n = info.param.file;
  for (char& c : n) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return n;
}

INSTANTIATE_TEST_SUITE_P(SharedData, SmokeRender,
                         ::testing::Values(Dataset{"nucleon/nucleon.nrrd", false}, Dataset{"walnut/walnut.vvd", true},
                                           Dataset{"ironProt.vtk", true}, Dataset{"hydrogen.vti", false},
                                           Dataset{"frog/frogtissue.mhd", true}, Dataset{"shear.nii.gz", true},
                                           Dataset{"FLAIR.nrrd", true}, Dataset{"MNI152_2009_template.nii.gz", true},
                                           Dataset{"mha.mha", true}, Dataset{"LIDC2.vti", true},
                                           Dataset{"brainmask.mgz", true}, Dataset{"enh.dcm", true}),
                         name);

}  // namespace
}  // namespace voltra::test
