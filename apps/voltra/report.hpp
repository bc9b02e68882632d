// Reports as JSON files, written atomically like images.
#pragma once

#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

namespace voltra::app {

void writeJson(const std::filesystem::path& path, const nlohmann::json& document);

// Median of values[first..]; 0 for an empty range.
double median(std::vector<double> values, std::size_t first = 0);
// Arithmetic mean; 0 for none. A sequence's cost per frame (its frames differ: a median hides
// the expensive ones).
double mean(const std::vector<double>& values);

}  // namespace voltra::app
