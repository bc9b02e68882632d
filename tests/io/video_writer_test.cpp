// The MP4 writer (io/video_writer.hpp) against an independent read-back through libavformat
// and libavcodec (support/video_probe.hpp): frame count, size, frame rate and duration, solid
// colours within the codec's tolerance, odd sizes padded, and failures leaving no file.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "io/video_writer.hpp"
#include "support/video_probe.hpp"

namespace voltra::io {
namespace {

namespace fs = std::filesystem;

// 4:2:0 at 8 bits, BT.601 limited range, there and back, through the encoder: a flat
// colour comes back within these (of 255, per channel) at 3 pixels or more from a colour
// edge, where the half-resolution chroma's filters no longer reach. Measured on the
// quadrants below; MPEG-4's 8x8 blocks at quantiser 2 leave more than x264 at CRF 18.
constexpr int kH264Tolerance = 2;
constexpr int kMpeg4Tolerance = 4;

struct Rgb {
  uint8_t r, g, b;
};

class VideoWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = fs::temp_directory_path() / ("voltra-video-" + std::to_string(::getpid()) + "-" +
                                              ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }

  std::vector<fs::path> files() const {
    std::vector<fs::path> found;
    for (const auto& entry : fs::directory_iterator(directory_)) found.push_back(entry.path());
    return found;
  }

  fs::path directory_;
};

// A frame whose pixel (x, y) is colourAt(x, y).
template <typename ColourAt>
std::vector<uint8_t> makeFrame(int width, int height, ColourAt colourAt) {
  std::vector<uint8_t> rgba(std::size_t(width) * height * 4);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const Rgb c = colourAt(x, y);
      uint8_t* p = &rgba[(std::size_t(y) * width + x) * 4];
      p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 255;
    }
  }
  return rgba;
}

void expectColour(const std::vector<uint8_t>& rgba, int width, int x, int y, Rgb expected,
                  int tolerance = kH264Tolerance) {
  const uint8_t* p = &rgba[(std::size_t(y) * width + x) * 4];
  EXPECT_NEAR(p[0], expected.r, tolerance) << "red at " << x << "," << y;
  EXPECT_NEAR(p[1], expected.g, tolerance) << "green at " << x << "," << y;
  EXPECT_NEAR(p[2], expected.b, tolerance) << "blue at " << x << "," << y;
}

TEST_F(VideoWriterTest, NFramesReadBackWithTheirSizeRateAndDuration) {
  const fs::path path = directory_ / "frames.mp4";
  const int frames = 12;
  {
    VideoWriter writer(path, 64, 48, {.fps = 24.0});
    EXPECT_EQ(writer.encoderName(), "libx264");  // Debian's libavcodec links libx264
    for (int i = 0; i < frames; ++i) {
      writer.addFrame(makeFrame(64, 48, [&](int x, int) { return Rgb{uint8_t(x * 4), uint8_t(i * 20), 128}; }));
    }
    writer.finish();
    EXPECT_EQ(writer.frameCount(), frames);
  }
  const test::VideoProbe probe = test::probeVideo(path);
  EXPECT_EQ(probe.codec, "h264");
  EXPECT_EQ(probe.pixelFormat, "yuv420p");
  EXPECT_EQ(probe.width, 64);
  EXPECT_EQ(probe.height, 48);
  EXPECT_EQ(probe.decodedFrames, frames);
  EXPECT_EQ(probe.streamFrames, frames);
  EXPECT_DOUBLE_EQ(probe.fps, 24.0);
  EXPECT_NEAR(probe.durationSeconds, frames / 24.0, 1e-9);
  EXPECT_EQ(files(), std::vector<fs::path>{path}) << "the temporary file is renamed, not left beside";
}

TEST_F(VideoWriterTest, AFractionalFrameRateIsKeptAsItsFraction) {
  const fs::path path = directory_ / "ntsc.mp4";
  VideoWriter writer(path, 32, 32, {.fps = 29.97, .codec = VideoCodec::kMpeg4});
  for (int i = 0; i < 5; ++i) writer.addFrame(makeFrame(32, 32, [](int, int) { return Rgb{10, 20, 30}; }));
  writer.finish();
  const test::VideoProbe probe = test::probeVideo(path);
  EXPECT_EQ(probe.codec, "mpeg4");
  EXPECT_EQ(probe.decodedFrames, 5);
  EXPECT_NEAR(probe.fps, 29.97, 1e-12);
  EXPECT_NEAR(probe.durationSeconds, 5 / 29.97, 1e-9);
}

// Four quadrants of flat colour, in both codecs and both input types (RGBA8 and float).
TEST_F(VideoWriterTest, SolidColoursDecodeToThemselvesWithinTheCodecsTolerance) {
  const Rgb quadrants[4] = {{230, 30, 40}, {20, 200, 60}, {40, 60, 220}, {128, 128, 128}};
  const auto colourAt = [&](int x, int y) { return quadrants[(x >= 32 ? 1 : 0) + (y >= 32 ? 2 : 0)]; };
  for (const VideoCodec codec : {VideoCodec::kH264, VideoCodec::kMpeg4}) {
    for (const bool floats : {false, true}) {
      const fs::path path = directory_ / "solid.mp4";
      {
        VideoWriter writer(path, 64, 64, {.fps = 10.0, .codec = codec});
        const std::vector<uint8_t> bytes = makeFrame(64, 64, colourAt);
        for (int i = 0; i < 3; ++i) {
          if (floats) {
            std::vector<float> rgba(bytes.begin(), bytes.end());
            for (float& v : rgba) v /= 255.0f;
            writer.addFrame(std::span<const float>(rgba));
          } else {
            writer.addFrame(std::span<const uint8_t>(bytes));
          }
        }
        writer.finish();
      }
      const test::VideoProbe probe = test::probeVideo(path);
      SCOPED_TRACE(probe.codec + (floats ? ", float frames" : ", RGBA8 frames"));
      ASSERT_EQ(probe.decodedFrames, 3);
      for (const auto& frame : probe.rgba) {
        for (int y = 0; y < 64; ++y) {
          for (int x = 0; x < 64; ++x) {
            if (std::abs(x - 31.5) < 3 || std::abs(y - 31.5) < 3) continue;
            expectColour(frame, 64, x, y, colourAt(x, y),
                         codec == VideoCodec::kH264 ? kH264Tolerance : kMpeg4Tolerance);
          }
        }
      }
    }
  }
}

TEST_F(VideoWriterTest, OddSizesArePaddedByRepeatingTheLastColumnAndRow) {
  const fs::path path = directory_ / "odd.mp4";
  const Rgb blue{30, 40, 220}, red{220, 30, 30}, green{30, 200, 40};
  // 33 x 17: red from column 17 on, green below row 8 left of it, blue above. The padding
  // column 33 and row 17 are red and (left) green only if they repeat column 32 and row 16.
  const auto colourAt = [&](int x, int y) { return x >= 17 ? red : y >= 9 ? green : blue; };
  {
    VideoWriter writer(path, 33, 17, {.fps = 5.0});
    EXPECT_EQ(writer.videoWidth(), 34);
    EXPECT_EQ(writer.videoHeight(), 18);
    writer.addFrame(makeFrame(33, 17, colourAt));
    writer.finish();
  }
  const test::VideoProbe probe = test::probeVideo(path);
  ASSERT_EQ(probe.width, 34);
  ASSERT_EQ(probe.height, 18);
  ASSERT_EQ(probe.decodedFrames, 1);
  const auto& frame = probe.rgba[0];
  for (int y = 0; y < 18; ++y) expectColour(frame, 34, 33, y, red);
  for (int x = 0; x < 14; ++x) expectColour(frame, 34, x, 17, green);
  for (int x = 20; x < 34; ++x) expectColour(frame, 34, x, 17, red);
}

TEST_F(VideoWriterTest, AnUnwritablePathFailsOnceNamingTheCallAndLeavesNoFile) {
  // /proc takes no new files, even for root: avio_open's own failure.
  const fs::path proc = "/proc/voltra-video-test.mp4";
  try {
    VideoWriter writer(proc, 16, 16);
    FAIL() << "a video opened in /proc";
  } catch (const Error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("cannot write video '/proc/voltra-video-test.mp4': avio_open: "), std::string::npos)
        << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  EXPECT_FALSE(fs::exists(proc));

  const fs::path missing = directory_ / "no-such-folder" / "out.mp4";
  try {
    VideoWriter writer(missing, 16, 16);
    FAIL() << "a video opened in a missing folder";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("does not exist"), std::string::npos) << error.what();
  }
  EXPECT_THROW(VideoWriter(directory_ / "out.avi", 16, 16), Error);
  EXPECT_TRUE(files().empty());
}

TEST_F(VideoWriterTest, AFailureMidwayOrNoFinishLeavesNoFile) {
  const fs::path path = directory_ / "broken.mp4";
  {
    VideoWriter writer(path, 16, 16);
    writer.addFrame(makeFrame(16, 16, [](int, int) { return Rgb{1, 2, 3}; }));
    EXPECT_EQ(files().size(), 1u) << "the temporary file exists while writing";
    EXPECT_THROW(writer.addFrame(makeFrame(8, 8, [](int, int) { return Rgb{1, 2, 3}; })), Error);
  }  // destroyed without finish()
  EXPECT_TRUE(files().empty());
  {
    VideoWriter writer(path, 16, 16);
    EXPECT_THROW(writer.finish(), Error);  // no frames
  }
  EXPECT_TRUE(files().empty());
  EXPECT_THROW(VideoWriter(path, 16, 16, {.fps = 0.0}), Error);
  EXPECT_THROW(VideoWriter(path, 0, 16), Error);
  EXPECT_TRUE(files().empty());
}

}  // namespace
}  // namespace voltra::io
