#include "report.hpp"

#include <algorithm>
#include <fstream>

#include "core/error.hpp"

namespace voltra::app {

void writeJson(const std::filesystem::path& path, const nlohmann::json& document) {
  std::error_code ec;
  const auto parent = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(parent, ec))
    fail("report '", path.string(), "': folder '", parent.string(), "' does not exist");
  const auto temporary = parent / concat(".", path.filename().string(), ".partial");
  {
    std::ofstream out(temporary);
    if (!out) fail("cannot write report '", path.string(), "'");
    out << document.dump(2) << "\n";
    if (!out) fail("cannot write report '", path.string(), "'");
  }
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    fail("cannot move the report into place at '", path.string(), "'");
  }
}

double median(std::vector<double> values, std::size_t first) {
  if (first >= values.size()) return 0.0;
  values.erase(values.begin(), values.begin() + std::ptrdiff_t(first));
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double mean(const std::vector<double>& values) {
  if (values.empty()) return 0.0;
  double sum = 0.0;
  for (const double v : values) sum += v;
  return sum / double(values.size());
}

}  // namespace voltra::app
