// The chart's PNG, read back: its size, series colours where the axes put the data, the
// front's dashes and rings, targets, legend samples; and failed writes (missing folder, a
// folder in the way, a chart too small or too wide for cairo) leave no file.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <unistd.h>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "plot/chart_layout.hpp"
#include "sample_charts.hpp"

namespace voltra::plot {
namespace {

namespace fs = std::filesystem;

struct Png {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<std::uint8_t> bytes;

  const std::uint8_t* at(int x, int y) const { return &bytes[(std::size_t(y) * width + x) * channels]; }
  bool is(int x, int y, Color c, int tolerance = 3) const {
    if (x < 0 || y < 0 || x >= width || y >= height) return false;
    const std::uint8_t* p = at(x, y);
    const float expected[3] = {c.r, c.g, c.b};
    for (int i = 0; i < 3; ++i) {
      if (std::abs(int(p[i]) - int(std::lround(expected[i] * 255.0f))) > tolerance) return false;
    }
    return true;
  }
  // Whether every pixel whose centre lies within `radius` of `centre` has colour `c`.
  bool filled(Point centre, double radius, Color c) const {
    for (int y = int(centre.y - radius) - 1; y <= int(centre.y + radius) + 1; ++y) {
      for (int x = int(centre.x - radius) - 1; x <= int(centre.x + radius) + 1; ++x) {
        if (std::hypot(x + 0.5 - centre.x, y + 0.5 - centre.y) <= radius && !is(x, y, c)) return false;
      }
    }
    return true;
  }
  bool dark(int x, int y) const {
    const std::uint8_t* p = at(x, y);
    return int(p[0]) + p[1] + p[2] < 3 * 90;
  }
  // Whether colour `c` appears within `radius` pixels of `centre`.
  bool near(Point centre, double radius, Color c) const {
    for (int y = int(centre.y - radius); y <= int(centre.y + radius); ++y) {
      for (int x = int(centre.x - radius); x <= int(centre.x + radius); ++x) {
        if (is(x, y, c)) return true;
      }
    }
    return false;
  }
  bool darkNear(Point centre, double radius) const {
    for (int y = int(centre.y - radius); y <= int(centre.y + radius); ++y) {
      for (int x = int(centre.x - radius); x <= int(centre.x + radius); ++x) {
        if (dark(x, y)) return true;
      }
    }
    return false;
  }
};

Png readPng(const fs::path& path) {
  auto input = OIIO::ImageInput::open(path.string());
  if (!input) throw std::runtime_error("cannot open " + path.string() + ": " + OIIO::geterror());
  Png png{input->spec().width, input->spec().height, input->spec().nchannels, {}};
  png.bytes.resize(std::size_t(png.width) * png.height * png.channels);
  if (!input->read_image(0, 0, 0, png.channels, OIIO::TypeDesc::UINT8, png.bytes.data())) {
    throw std::runtime_error("cannot read " + path.string() + ": " + input->geterror());
  }
  return png;
}

int px(double v) { return int(std::floor(v)); }

class ChartPng : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("voltra-plot-" + std::to_string(::getpid()) + "-" +
                                           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  // The names in the test's folder, to see that nothing (no temporary either) was left.
  std::vector<std::string> contents() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(folder_)) names.push_back(entry.path().filename().string());
    return names;
  }

  fs::path folder_;
};

TEST_F(ChartPng, HasTheRequestedSizeAndSeriesWhereTheAxesPutThem) {
  LogLogChart chart = sampleChart();
  chart.front.clear();  // drawn over the series' markers; checked below
  chart.targets.clear();
  const fs::path file = folder_ / "chart.png";
  writeLogLogChart(chart, file);
  EXPECT_EQ(contents(), std::vector<std::string>{"chart.png"});
  const Png png = readPng(file);
  EXPECT_EQ(png.width, chart.width);
  EXPECT_EQ(png.height, chart.height);
  ASSERT_GE(png.channels, 3);

  const ChartLayout layout = layOutChart(chart);
  EXPECT_TRUE(png.is(2, 2, {1.0f, 1.0f, 1.0f, 1.0f}));  // the background
  for (std::size_t s = 0; s < 2; ++s) {  // the filled markers: solid around their centres, beyond the line's width
    for (const ChartPoint& p : chart.series[s].points) {
      const Point at = layout.at(p);
      ASSERT_TRUE(layout.plot.contains(at));
      EXPECT_TRUE(png.filled(at, 2.5, chart.series[s].color)) << "series " << s << " at " << at.x << ", " << at.y;
    }
  }
  // The hollow peer marker: its colour around the point, white inside.
  const Point peer = layout.at(chart.series[2].points[0]);
  EXPECT_TRUE(png.near(peer, 7.0, chart.series[2].color));
  EXPECT_TRUE(png.is(px(peer.x), px(peer.y), {1.0f, 1.0f, 1.0f, 1.0f}, 40));
  // Between a series' two points, its line.
  const Point a0 = layout.at(chart.series[1].points[0]), a1 = layout.at(chart.series[1].points[1]);
  EXPECT_TRUE(png.near({0.5 * (a0.x + a1.x), 0.5 * (a0.y + a1.y)}, 1.0, chart.series[1].color));
}

TEST_F(ChartPng, DrawsTheFrontDashedAndRingedAndTheTargets) {
  const LogLogChart chart = sampleChart();
  const fs::path file = folder_ / "chart.png";
  writeLogLogChart(chart, file);
  const Png png = readPng(file);
  const ChartLayout layout = layOutChart(chart);
  for (const ChartPoint& p : chart.front) {
    const Point at = layout.at(p);
    EXPECT_TRUE(png.darkNear({at.x, at.y - 9.5}, 1.0)) << "no ring above " << at.x << ", " << at.y;
    EXPECT_TRUE(png.darkNear({at.x - 9.5, at.y}, 1.0)) << "no ring left of " << at.x << ", " << at.y;
  }
  // Along the front: dashes (dark) and gaps (the series' own line shows through).
  const Point f0 = layout.at(chart.front[0]), f1 = layout.at(chart.front[1]);
  int dashes = 0, gaps = 0;
  for (double t = 0.2; t <= 0.8; t += 0.005) {
    const Point p{f0.x + t * (f1.x - f0.x), f0.y + t * (f1.y - f0.y)};
    dashes += png.dark(px(p.x), px(p.y));
    gaps += png.is(px(p.x), px(p.y), chart.series[0].color, 10);
  }
  EXPECT_GT(dashes, 20);
  EXPECT_GT(gaps, 10);
  const Point target = layout.at(chart.targets[0]);
  EXPECT_TRUE(png.dark(px(target.x), px(target.y)));
}

TEST_F(ChartPng, DrawsALegendSampleForEveryRow) {
  const LogLogChart chart = sampleChart();
  const fs::path file = folder_ / "chart.png";
  writeLogLogChart(chart, file);
  const Png png = readPng(file);
  const ChartLayout layout = layOutChart(chart);
  ASSERT_EQ(layout.legendRows.size(), 5u);
  for (const LegendRow& row : layout.legendRows) {
    const Point c = row.sampleCentre;
    switch (row.sample) {
      case LegendSample::kSeries:
        EXPECT_TRUE(png.near(c, 6.0, chart.series[row.series].color)) << chart.series[row.series].label;
        break;
      case LegendSample::kFront: EXPECT_TRUE(png.darkNear({c.x, c.y - 9.5}, 1.0)); break;
      case LegendSample::kTargets: EXPECT_TRUE(png.dark(px(c.x), px(c.y))); break;
    }
    // The label: some ink on its first baseline's row of text.
    EXPECT_TRUE(png.darkNear({row.textOrigin.x + 4.0, row.textOrigin.y - 5.0}, 4.0));
  }
}

TEST_F(ChartPng, LeavesOutPointsLogAxesCannotShow) {
  LogLogChart chart = sampleChart();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const ChartPoint bad : {ChartPoint{0.0, 1e-3}, {-1.0, 1e-3}, {5.0, 0.0}, {nan, 1e-3}, {5.0, -nan}}) {
    chart.series[1].points.insert(chart.series[1].points.begin() + 1, bad);
    chart.front.push_back(bad);
    chart.targets.push_back(bad);
  }
  const fs::path file = folder_ / "chart.png";
  writeLogLogChart(chart, file);
  const Png png = readPng(file);
  const ChartLayout layout = layOutChart(chart);
  // The line joins the good points across the left-out ones.
  const Point a0 = layout.at(chart.series[1].points.front()), a1 = layout.at(chart.series[1].points.back());
  EXPECT_TRUE(png.near({0.5 * (a0.x + a1.x), 0.5 * (a0.y + a1.y)}, 1.0, chart.series[1].color));

  LogLogChart empty;  // nothing to plot: axes and frame only
  empty.series.push_back({"nothing", {{0.0, 0.0}}, seriesColor(0)});
  writeLogLogChart(empty, folder_ / "empty.png");
  EXPECT_EQ(readPng(folder_ / "empty.png").width, empty.width);
}

TEST_F(ChartPng, WritingIntoAMissingFolderFailsAndLeavesNoFile) {
  const fs::path file = folder_ / "missing" / "chart.png";
  try {
    writeLogLogChart(sampleChart(), file);
    FAIL() << "wrote into a missing folder";
  } catch (const Error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(file.string()), std::string::npos) << message;
    EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
  }
  EXPECT_TRUE(contents().empty());
}

TEST_F(ChartPng, FailedWritesLeaveNoFile) {
  // A folder where the file should go.
  fs::create_directory(folder_ / "chart.png");
  EXPECT_THROW(writeLogLogChart(sampleChart(), folder_ / "chart.png"), Error);
  EXPECT_EQ(contents(), std::vector<std::string>{"chart.png"});
  EXPECT_TRUE(fs::is_empty(folder_ / "chart.png"));
  // A chart too small to lay out.
  LogLogChart tiny = sampleChart();
  tiny.width = 32;
  tiny.height = 32;
  try {
    writeLogLogChart(tiny, folder_ / "tiny.png");
    FAIL() << "drew a 32x32 chart";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("tiny.png"), std::string::npos) << error.what();
  }
  EXPECT_EQ(contents(), std::vector<std::string>{"chart.png"});
  // Wider than cairo's image surfaces go: its status becomes the error.
  LogLogChart wide = sampleChart();
  wide.width = 40000;
  try {
    writeLogLogChart(wide, folder_ / "wide.png");
    FAIL() << "drew a chart wider than cairo allows";
  } catch (const Error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("wide.png"), std::string::npos) << message;
    EXPECT_NE(message.find("cairo: "), std::string::npos) << message;
  }
  EXPECT_EQ(contents(), std::vector<std::string>{"chart.png"});
}

}  // namespace
}  // namespace voltra::plot
