// Usage errors as users meet them: a missing -o, an unknown option, a bad value, no verb.
// Each is one `voltra: error: ...` line with exit status 1, like every other error, while
// --help still prints the usage and succeeds. No GPU is needed.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_voltra.hpp"

namespace voltra::test {
namespace {

namespace fs = std::filesystem;

void expectUsageError(const std::string& arguments, const std::string& needle) {
  const CommandResult run = runVoltra(arguments);
  EXPECT_EQ(run.exitCode, 1) << arguments << ":\n" << run.output;
  EXPECT_EQ(run.output.rfind("voltra: error: ", 0), 0u) << arguments << ":\n" << run.output;
  EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << arguments << ":\n" << run.output;
  EXPECT_NE(run.output.find(needle), std::string::npos) << "expected '" << needle << "' in:\n" << run.output;
}

TEST(Usage, ErrorsAreOneLineAndExitOne) {
  expectUsageError("render", "--output is required");
  expectUsageError("render -o out.png --no-such-option", "--no-such-option");
  expectUsageError("render -o out.png --frames 0", "--frames");
  expectUsageError("info", "file is required");
  expectUsageError("", "subcommand");
  expectUsageError("animate -o out.mp4", "--frames is required");
  expectUsageError("paint", "unknown command 'paint' (the commands are render, animate, bench, info");
}

TEST(Usage, HelpStillPrintsTheUsage) {
  for (const std::string& arguments :
       {std::string("--help"), std::string("render --help"), std::string("animate --help")}) {
    const CommandResult run = runVoltra(arguments);
    EXPECT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("Usage"), std::string::npos) << run.output;
    EXPECT_EQ(run.output.find("voltra: error"), std::string::npos) << run.output;
  }
  EXPECT_NE(runVoltra("render --help").output.find("--output"), std::string::npos);
  EXPECT_NE(runVoltra("animate --help").output.find("--frames"), std::string::npos);
}

// `info` and `render` take the same spellings of volume keys: the one the error message
// names (volume.component) and the short one info always took (component).
TEST(Usage, InfoTakesTheComponentKeyTheErrorNames) {
  const fs::path directory = makeTestDirectory("voltra-usage-");
  const fs::path raw = directory / "two.raw";
  {
    std::ofstream out(raw, std::ios::binary);
    for (int i = 0; i < 8; ++i) out.put(char(i)).put(char(100 + i));  // two uint8 components
    std::ofstream(directory / "two.raw.json") << R"({"dims": [2, 2, 2], "type": "uint8", "components": 2})";
  }
  const CommandResult refused = runVoltra("info " + raw.string());
  EXPECT_EQ(refused.exitCode, 1);
  EXPECT_NE(refused.output.find("volume.component"), std::string::npos) << refused.output;
  for (const char* key : {"volume.component=1", "component=1"}) {
    const CommandResult run = runVoltra("info --json " + raw.string() + " --set " + key);
    ASSERT_EQ(run.exitCode, 0) << key << ": " << run.output;
    const auto info = nlohmann::json::parse(run.output);
    EXPECT_EQ(info["component"], 1) << key;
    EXPECT_EQ(info["value_range"][0], 100.0) << key;
  }
  // A scene key is no volume key: info says so rather than ignoring it.
  const CommandResult scene = runVoltra("info " + raw.string() + " --set component=1 --set mode=mip");
  EXPECT_EQ(scene.exitCode, 1);
  EXPECT_NE(scene.output.find("info takes volume keys only"), std::string::npos) << scene.output;
  fs::remove_all(directory);
}

}  // namespace
}  // namespace voltra::test
