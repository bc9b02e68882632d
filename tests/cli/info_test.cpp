// `voltra info` as users meet it: datasets described in text and JSON, with load time and
// memory (multi-frame DICOM made here: their rescale, their peak); bad input refused with
// one line naming the file and a non-zero exit. No GPU is needed.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/vdb_reader.hpp"
#include "run_voltra.hpp"
#include "support/dicom_writer.hpp"
#include "support/made_volumes.hpp"
#include "volume/volume.hpp"

namespace voltra::test {
namespace {

namespace fs = std::filesystem;

CommandResult voltra(const std::string& arguments) { return runVoltra(arguments); }

std::string data(const std::string& relative) { return std::string(VOLTRA_SHARED_DATA_DIR) + "/" + relative; }

TEST(InfoCommand, DescribesADatasetAsText) {
  const CommandResult run = voltra("info " + data("mha.mha"));
  ASSERT_EQ(run.exitCode, 0) << run.output;
  for (const char* needle : {"MetaImage", "64 x 64 x 37", "int16", "3.4375 3.4375 3.8", "0 .. 6690", "0 NaN/Inf",
                             "histogram", "load", "direction    [1 0 0] [0 -1 0] [0 0 1]"}) {
    EXPECT_NE(run.output.find(needle), std::string::npos) << "expected '" << needle << "' in:\n" << run.output;
  }
}

TEST(InfoCommand, JsonHasEveryField) {
  const CommandResult run = voltra("info --json " + data("shear.nii.gz"));
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const auto info = nlohmann::json::parse(run.output);
  EXPECT_EQ(info["format"], "NIfTI-1");
  EXPECT_EQ(info["dims"], nlohmann::json({306, 422, 54}));
  EXPECT_EQ(info["type"], "float32");
  EXPECT_EQ(info["file_type"], "uint8");
  EXPECT_EQ(info["modality"], "CT");
  EXPECT_NEAR(info["rescale"]["slope"].get<double>(), 7.1098, 1e-4);
  EXPECT_NEAR(info["value_range"][0].get<double>(), -1024.0, 1e-3);
  EXPECT_EQ(info["non_finite_voxels"], 0);
  EXPECT_EQ(info["memory_bytes"], 306 * 422 * 54 * 4);
  // A CT in HU: the default composite scene takes ct-bone and its window.
  EXPECT_EQ(info["data"], "CT in Hounsfield units");
  EXPECT_EQ(info["default_window"], nlohmann::json({100.0, 1500.0}));
  EXPECT_EQ(info["labels"], nullptr);
  for (const char* key :
       {"spacing", "origin", "direction", "bounds", "histogram", "load_ms", "peak_rss_growth_bytes", "notes"}) {
    EXPECT_TRUE(info.contains(key)) << key;
  }
  EXPECT_GT(info["load_ms"].get<double>(), 0.0);
  EXPECT_EQ(info["histogram"]["bins"].size(), 32u);
  EXPECT_TRUE(info["histogram"]["percentiles"].contains("p50"));
}

// A sparse OpenVDB grid is described by what it stores, not by its box (1.6e9 voxels,
// 6 GiB dense): memory in MiB, storage "sparse", and a window from its active values.
TEST(InfoCommand, SparseGridReportsItsStoredMemory) {
  const fs::path file = fs::temp_directory_path() / ("voltra-info-" + std::to_string(::getpid()) + ".vdb");
  Volume grid = Volume::sparse({1280, 1024, 1280}, 0.0f);
  for (int z = 0; z < 16; ++z)
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) {
        grid.setSparseValue({x, y, z}, 0.5f + float(x) / 32.0f);
        grid.setSparseValue({1279 - x, 1023 - y, 1279 - z}, 1.0f);
      }
  io::writeVdb(grid, file);
  const CommandResult run = voltra("info --json " + file.string());
  fs::remove(file);
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const auto info = nlohmann::json::parse(run.output);
  EXPECT_EQ(info["dims"], nlohmann::json({1280, 1024, 1280}));
  EXPECT_EQ(info["storage"], "sparse");
  EXPECT_LT(info["memory_bytes"].get<double>(), 64.0 * (1 << 20));
  EXPECT_LT(info["peak_rss_growth_bytes"].get<double>(), 256.0 * (1 << 20));
  EXPECT_GE(info["default_window"][0].get<double>(), 0.5);
}

TEST(InfoCommand, RawNeedsItsDimensionsWhichSetGives) {
  const fs::path raw = fs::temp_directory_path() / ("voltra-info-" + std::to_string(::getpid()) + ".raw");
  {
    std::ofstream out(raw, std::ios::binary);
    for (int i = 0; i < 4 * 4 * 4; ++i) out.put(char(i));
  }
  const CommandResult refused = voltra("info " + raw.string());
  EXPECT_EQ(refused.exitCode, 1);
  EXPECT_NE(refused.output.find("volume.dims"), std::string::npos) << refused.output;
  const CommandResult run = voltra("info --json " + raw.string() + " --set dims=[4,4,4] --set type=uint8");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_EQ(nlohmann::json::parse(run.output)["value_range"][1], 63.0);
  fs::remove(raw);
}

// An RT Dose's stored integers times Dose Grid Scaling are Gy: info shows the values in Gy
// and the rescale that made them.
TEST(InfoCommand, RtDoseShowsItsDoseGridScaling) {
  const fs::path file = fs::temp_directory_path() / ("voltra-info-" + std::to_string(::getpid()) + "-RD.dcm");
  MultiFrameDicom dose{.columns = 4, .rows = 4, .frames = 3, .bitsAllocated = 32, .bitsStored = 32};
  std::vector<uint32_t> stored(48, 795000);
  stored[0] = 0;  // one voxel of 0 Gy, so that the range is not a single value
  dose.pixels = pixelBytes(stored);
  dose.doseGridScaling = 1e-6;
  writeMultiFrameDicom(file, dose);
  const CommandResult run = voltra("info " + file.string());
  fs::remove(file);
  ASSERT_EQ(run.exitCode, 0) << run.output;
  for (const char* needle :
       {"DICOM (RT Dose)", "uint32 in the file", "rescale      value = stored * 1e-06 + 0 (Dose Grid Scaling)",
        "values       0 .. 0.795"}) {
    EXPECT_NE(run.output.find(needle), std::string::npos) << "expected '" << needle << "' in:\n" << run.output;
  }
}

// An Enhanced MR of uint16 with a rescale per frame: info names the stored type, and the load
// holds the volume and a frame, not copies of the whole file (a fresh process measures it).
TEST(InfoCommand, EnhancedMrShowsTheStoredTypeAndPeaksBelowTwiceTheVolume) {
  const fs::path file = fs::temp_directory_path() / ("voltra-info-" + std::to_string(::getpid()) + "-enh.dcm");
  MultiFrameDicom mr{.columns = 256, .rows = 256, .frames = 64, .bitsStored = 12};
  std::vector<uint16_t> stored(std::size_t(256) * 256 * 64);
  for (std::size_t i = 0; i < stored.size(); ++i) stored[i] = uint16_t((i * 7) % 4096);
  mr.pixels = pixelBytes(stored);
  for (int f = 0; f < 64; ++f) mr.frameRescale.push_back({0.5 + 0.01 * f, 2.0});
  writeMultiFrameDicom(file, mr);
  const CommandResult run = voltra("info --json " + file.string());
  fs::remove(file);
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const auto info = nlohmann::json::parse(run.output);
  EXPECT_EQ(info["file_type"], "uint16");
  EXPECT_EQ(info["type"], "float32");
  EXPECT_EQ(info["rescale"]["slope"], 0.5);
  EXPECT_EQ(info["memory_bytes"], 256 * 256 * 64 * 4);
  ::testing::Test::RecordProperty("peak_over_volume", std::to_string(info["peak_over_volume"].get<double>()));
  // 1.16 measured; 1.65 without malloc_trim after ITK's header pass; 5.6 with ITK reading the pixels.
  EXPECT_LT(info["peak_over_volume"].get<double>(), 1.5) << info["peak_rss_growth_bytes"];
  EXPECT_GT(info["peak_over_volume"].get<double>(), 0.5) << "the probe saw no growth at all";
}

// A segmentation is recognised as one, in text and JSON; an 8-bit scan of the same shapes
// (noise on its values) is not.
TEST(InfoCommand, SaysWhatALabelMapIs) {
  const fs::path raw = fs::temp_directory_path() / ("voltra-info-labels-" + std::to_string(::getpid()) + ".raw");
  const Volume labels = madeLabels({40, 40, 40}, VoxelType::kUint8);
  Volume scan = labels;
  for (std::size_t i = 0; i < scan.voxelCount(); ++i) scan.setRawValue(i, 50.0 * labels.rawValue(i) + double(i % 7));
  const std::string keys = " --set dims=[40,40,40] --set type=uint8";
  for (const Volume* volume : {&labels, static_cast<const Volume*>(&scan)}) {
    std::ofstream(raw, std::ios::binary)
        .write(reinterpret_cast<const char*>(volume->bytes().data()), std::streamsize(volume->bytes().size()));
    const CommandResult text = voltra("info " + raw.string() + keys);
    ASSERT_EQ(text.exitCode, 0) << text.output;
    const bool isLabels = volume == &labels;
    EXPECT_EQ(text.output.find("data         label map, 3 labels") != std::string::npos, isLabels) << text.output;
    const CommandResult json = voltra("info --json " + raw.string() + keys);
    ASSERT_EQ(json.exitCode, 0) << json.output;
    const auto info = nlohmann::json::parse(json.output);
    EXPECT_EQ(info["labels"], isLabels ? nlohmann::json(3) : nlohmann::json(nullptr));
    if (isLabels) {
      EXPECT_EQ(info["default_window"], nlohmann::json({-0.5, 3.5}));
    }
  }
  fs::remove(raw);
}

// What the defaults take each dataset for (docs/scene.md, "Defaults from the data").
TEST(InfoCommand, SaysWhatEachDatasetIs) {
  const std::pair<const char*, const char*> datasets[] = {{"frog/frogtissue.mhd", "label map, 25 labels"},
                                                          {"shear.nii.gz", "CT in Hounsfield units"},
                                                          {"FLAIR.nrrd", "MR"},
                                                          {"brainmask.mgz", "MR"},
                                                          {"enh.dcm", "MR"},
                                                          {"LIDC2.vti", "measurements (no modality)"},
                                                          {"hydrogen.vti", "measurements (no modality)"}};
  for (const auto& [file, kind] : datasets) {
    const CommandResult run = voltra("info --json " + data(file));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_EQ(nlohmann::json::parse(run.output)["data"], kind) << file;
  }
}

TEST(InfoCommand, BadInputIsOneLineAndExitOne) {
  for (const std::string& path :
       {std::string("/no/such/volume.nrrd"), fs::temp_directory_path().string() + "/voltra-missing.mgz"}) {
    const CommandResult run = voltra("info " + path);
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_NE(run.output.find("voltra: error: "), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("does not exist"), std::string::npos) << run.output;
    EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
  }
}

}  // namespace
}  // namespace voltra::test
