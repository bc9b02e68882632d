// Helpers for the I/O tests: a scratch folder per test, files written from bytes, and an
// expectation that a load fails with a message naming the file and the problem.
#pragma once

#include <unistd.h>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/volume_source.hpp"
#include "scene/scene_json.hpp"

namespace voltra::test {

namespace fs = std::filesystem;

inline std::string dataPath(const std::string& relative) {
  return std::string(VOLTRA_SHARED_DATA_DIR) + "/" + relative;
}

// A fresh folder under the system's temporary directory, removed with the fixture.
class ScratchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "-" + info->name();
    for (char& c : name) {
      if (c == '/') c = '_';  // parameterized tests: "Prefix/Suite.Name/0"
    }
    directory_ = fs::temp_directory_path() / ("voltra-io-" + std::to_string(::getpid()) + "-" + name);
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  // VOLTRA_KEEP_TEST_FILES=1 keeps the folder, to look at what a test wrote.
  void TearDown() override {
    if (!std::getenv("VOLTRA_KEEP_TEST_FILES")) fs::remove_all(directory_);
  }

  fs::path file(const std::string& name) const { return directory_ / name; }
  fs::path writeBytes(const std::string& name, const void* data, std::size_t size) {
    std::ofstream out(file(name), std::ios::binary);
    out.write(static_cast<const char*>(data), std::streamsize(size));
    return file(name);
  }
  fs::path writeBytes(const std::string& name, const std::vector<char>& bytes) {
    return writeBytes(name, bytes.data(), bytes.size());
  }
  fs::path writeText(const std::string& name, const std::string& text) {
    return writeBytes(name, text.data(), text.size());
  }

  fs::path directory_;
};

inline std::vector<char> readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Loads what a scene's "volume" object names, through the same parser users go through.
inline io::LoadedVolume load(const nlohmann::json& volume) {
  const Scene scene = parseScene({{"volume", volume}}, "/");
  return io::loadVolume(scene.volume);
}
inline io::LoadedVolume loadFile(const fs::path& path) { return load({{"file", path.string()}}); }

// The load fails with a voltra::Error whose message holds every needle.
inline void expectLoadError(const nlohmann::json& volume, const std::vector<std::string>& needles) {
  try {
    load(volume);
    ADD_FAILURE() << "loading " << volume.dump() << " succeeded";
  } catch (const Error& error) {
    const std::string message = error.what();
    for (const std::string& needle : needles) {
      EXPECT_NE(message.find(needle), std::string::npos) << "expected '" << needle << "' in: " << message;
    }
    EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
  }
}
inline void expectFileError(const fs::path& path, const std::vector<std::string>& needles) {
  std::vector<std::string> all = needles;
  all.push_back(path.filename().string());
  expectLoadError({{"file", path.string()}}, all);
}

}  // namespace voltra::test
