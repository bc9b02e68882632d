// Error metrics, progress formatting and the CSV table of a study.
#include <cmath>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "study/image_error.hpp"
#include "study/progress.hpp"
#include "study/results.hpp"

namespace voltra::app {
namespace {

TEST(ImageError, RmseMaxAbsAndPsnrAgree) {
  // Two pixels; RGB differs by 0.1 in one channel, alpha by 0.2 in one pixel.
  const std::vector<float> reference = {0.5f, 0.5f, 0.5f, 1.0f, 0.2f, 0.2f, 0.2f, 1.0f};
  const std::vector<float> actual = {0.6f, 0.5f, 0.5f, 1.0f, 0.2f, 0.2f, 0.2f, 0.8f};
  const ImageError e = compareRgba(actual, reference);
  EXPECT_NEAR(e.rmse, std::sqrt((0.01 + 0.04) / 8.0), 1e-7);
  EXPECT_NEAR(e.rmseRgb, std::sqrt(0.01 / 6.0), 1e-7);
  EXPECT_NEAR(e.maxAbs, 0.2, 1e-7);
  EXPECT_NEAR(e.psnr, 20.0 * std::log10(1.0 / e.rmse), 1e-9);
  EXPECT_TRUE(std::isinf(compareRgba(reference, reference).psnr));
  EXPECT_EQ(compareRgba(reference, reference).rmse, 0.0);
  EXPECT_THROW(compareRgba(std::vector<float>(4), std::vector<float>(8)), Error);
}

TEST(ImageError, RgbImagesAgainstRgbaReferences) {
  const std::vector<float> reference = {0.5f, 0.5f, 0.5f, 1.0f};
  const std::vector<float> rgb = {0.5f, 0.6f, 0.5f};
  const ImageError e = compareRgb(rgb, reference);
  EXPECT_NEAR(e.rmseRgb, std::sqrt(0.01 / 3.0), 1e-7);
  EXPECT_EQ(e.rmse, e.rmseRgb);
  EXPECT_THROW(compareRgb(std::vector<float>(6), reference), Error);
  EXPECT_NEAR(psnrOfRmse(1e-3), 60.0, 1e-9);
}

TEST(Progress, FormatsDurationsBarsAndEstimates) {
  EXPECT_EQ(formatDuration(0.0), "0:00");
  EXPECT_EQ(formatDuration(65.4), "1:05");
  EXPECT_EQ(formatDuration(3723.0), "1:02:03");
  EXPECT_EQ(formatDuration(-1.0), "-");
  EXPECT_EQ(progressBar(0.5, 10), "[#####.....]");
  EXPECT_EQ(progressBar(2.0, 4), "[####]");
  EXPECT_DOUBLE_EQ(remainingSeconds(10.0, 1.0, 4.0), 30.0);
  EXPECT_LT(remainingSeconds(10.0, 0.0, 4.0), 0.0);  // unknown before anything is done
}

TEST(Progress, WritesOneLinePerItemWhenNotATerminal) {
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  Progress progress({1.0, 3.0}, false, out);
  progress.begin(0, "a");
  progress.end(0, "first done");
  progress.begin(1, "b");
  progress.end(1, "second done");
  progress.finish();
  std::rewind(out);
  std::string text;
  for (int c; (c = std::fgetc(out)) != EOF;) text += char(c);
  std::fclose(out);
  EXPECT_NE(text.find("1/2"), std::string::npos) << text;
  EXPECT_NE(text.find("2/2"), std::string::npos) << text;
  EXPECT_NE(text.find("second done\n"), std::string::npos) << text;
  EXPECT_EQ(text.find('\r'), std::string::npos) << text;
}

TEST(Results, CsvHasTheSweptKeysThenTheMeasures) {
  const Design design = cartesianDesign({parseSweep("mode=composite,\"a,b\""), parseSweep("step=1,0.5")});
  std::vector<StudyRow> rows;
  for (std::size_t i = 0; i < design.configurations.size(); ++i) {
    StudyRow row;
    row.configuration = design.configurations[i];
    row.method = methodLabel(row.configuration);
    row.gpuMs = 10.0 / double(i + 1);
    row.error.rmse = row.error.rmseRgb = 1e-3 * double(i + 1);
    row.error.psnr = psnrOfRmse(row.error.rmse);
    rows.push_back(row);
  }
  markPareto(rows, PlotMetric::kRmseRgb);
  EXPECT_TRUE(rows[0].pareto);  // most accurate
  EXPECT_TRUE(rows[3].pareto);  // fastest
  const std::string csv = studyCsv(design, rows);
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header, "mode,step,method,gpu_ms,rmse,rmse_rgb,max_abs,psnr,samples,pareto");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
  EXPECT_NE(csv.find("\"\"\"a,b\"\"\""), std::string::npos) << csv;  // a quoted field, quotes doubled
  const nlohmann::json json = rowsJson(design, rows);
  ASSERT_EQ(json.size(), 4u);
  EXPECT_EQ(json[2]["mode"], "a,b");
  EXPECT_EQ(json[1]["step"], 0.5);
  EXPECT_EQ(csvField("plain"), "plain");
}

}  // namespace
}  // namespace voltra::app
