#include "info_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/volume_source.hpp"
#include "scene/scene_json.hpp"

namespace voltra::app {
namespace {

using nlohmann::json;

constexpr int kSparkBins = 32;

struct Histogram {
  std::vector<std::uint64_t> counts;                   // kSparkBins over [min, max]
  std::vector<std::pair<double, double>> percentiles;  // (fraction, value)
};

// Percentiles from a fine histogram (4096 bins over the finite range), the sparkline from
// a coarse one.
Histogram histogramOf(const Volume& volume) {
  const ValueRange range = volume.range();
  constexpr std::size_t kFine = 4096;
  std::vector<std::uint64_t> fine(kFine, 0);
  const double width = range.max > range.min ? range.max - range.min : 1.0;
  std::uint64_t total = 0;
  volume.forEachValue([&](double x, std::uint64_t count) {
    if (!std::isfinite(x)) return;
    fine[std::min(kFine - 1, std::size_t((x - range.min) / width * kFine))] += count;
    total += count;
  });
  Histogram h;
  h.counts.assign(kSparkBins, 0);
  for (std::size_t i = 0; i < kFine; ++i) h.counts[i * kSparkBins / kFine] += fine[i];
  for (double fraction : {0.005, 0.05, 0.25, 0.5, 0.75, 0.95, 0.995}) {
    const double target = fraction * double(total);
    double seen = 0.0, value = range.max;
    for (std::size_t i = 0; i < kFine; ++i) {
      if (fine[i] > 0 && seen + double(fine[i]) >= target) {
        value = range.min + (double(i) + (target - seen) / double(fine[i])) / kFine * width;
        break;
      }
      seen += double(fine[i]);
    }
    if (isInteger(volume.type())) value = std::round(value);
    h.percentiles.emplace_back(fraction, std::clamp(value, range.min, range.max));
  }
  return h;
}

// One character per bin, heights on a log scale so that a dominant background does not
// flatten everything else; a space is an empty bin.
std::string sparkline(const std::vector<std::uint64_t>& counts) {
  static const char* blocks[] = {"\u2581", "\u2582", "\u2583", "\u2584", "\u2585", "\u2586", "\u2587", "\u2588"};
  const std::uint64_t peak = *std::max_element(counts.begin(), counts.end());
  std::string out;
  for (std::uint64_t c : counts) {
    if (c == 0 || peak == 0) {
      out += " ";
      continue;
    }
    const double level = std::log1p(double(c)) / std::log1p(double(peak));
    out += blocks[std::clamp(int(level * 7.999), 0, 7)];
  }
  return out;
}

std::string number(double v) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.6g", v);
  return text;
}

std::string triple(glm::dvec3 v) { return number(v.x) + " " + number(v.y) + " " + number(v.z); }

std::string bytesText(double bytes) {
  char text[64];
  if (bytes >= double(1 << 30))
    std::snprintf(text, sizeof(text), "%.2f GiB", bytes / double(1 << 30));
  else
    std::snprintf(text, sizeof(text), "%.1f MiB", bytes / double(1 << 20));
  return text;
}

json vec(glm::dvec3 v) { return {v.x, v.y, v.z}; }

}  // namespace

void addInfoCommand(CLI::App& app, InfoOptions& options) {
  CLI::App* info = app.add_subcommand("info", "describe a volume file: format, geometry, values, load time");
  info->add_option("file", options.file, "volume file or folder (DICOM series, image stack, vtk.js)")->required();
  info->add_flag("--json", options.json, "print JSON instead of text");
  info->add_option("--set", options.overrides, "a volume key, e.g. --set dims=[64,64,64] --set type=uint16 for raw")
      ->take_all();
}

int runInfo(const InfoOptions& options) {
  json document = {{"volume", {{"file", options.file}}}};
  for (const std::string& assignment : options.overrides) {
    applySceneOverride(document, assignment);
    // info reads a volume and nothing else: other scene keys would be silently ignored.
    for (const auto& [key, value] : document.items()) {
      if (key != "volume") fail("--set '", assignment, "': info takes volume keys only (", key, " is a scene key)");
    }
  }
  Scene scene = parseScene(document, ".");
  const io::LoadedVolume loaded = io::loadVolume(scene.volume);
  const Volume& volume = loaded.volume;
  io::adoptFileDefaults(scene.volume, loaded);
  const DataDescription data = resolveDefaults(scene, volume);
  const Histogram histogram = histogramOf(volume);
  const ValueRange range = volume.range();
  const glm::dmat3 a = volume.indexToWorld();
  glm::dvec3 lo(1e300), hi(-1e300);
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 p =
        volume.origin + a * (glm::dvec3(c & 1, (c >> 1) & 1, (c >> 2) & 1) * glm::dvec3(volume.dims()));
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  std::string percentileText;
  for (const auto& [fraction, value] : histogram.percentiles) {
    percentileText +=
        (percentileText.empty() ? "" : " ") + std::string("p") + number(fraction * 100) + " " + number(value);
  }
  const std::string summary = "|" + sparkline(histogram.counts) + "| " + percentileText;
  const std::size_t memory = volume.storageBytes();
  // What the load cost beyond the volume it made: the readers aim to stay below 2.
  const double peakOverVolume = double(loaded.info.peakRssDeltaBytes) / double(std::max<std::size_t>(memory, 1));
  const glm::ivec3 d = volume.dims();

  if (options.json) {
    json out = {
        {"file", scene.volume.file.string()},
        {"format", loaded.info.format},
        {"dims", {d.x, d.y, d.z}},
        {"voxels", volume.voxelCount()},
        {"type", std::string(voxelTypeName(volume.type()))},
        {"file_type", loaded.info.fileType},
        {"components", loaded.info.components},
        {"component", loaded.info.component},
        {"spacing", vec(volume.spacing)},
        {"origin", vec(volume.origin)},
        {"origin_voxel_centre", vec(volume.origin + a * glm::dvec3(0.5))},
        {"direction", {vec(volume.direction[0]), vec(volume.direction[1]), vec(volume.direction[2])}},
        {"bounds", {vec(lo), vec(hi)}},
        {"value_range", {range.min, range.max}},
        {"non_finite_voxels", loaded.nonFiniteVoxels},
        {"memory_bytes", memory},
        {"storage", volume.isSparse() ? "sparse" : "dense"},
        {"histogram", {{"bins", histogram.counts}, {"summary", summary}}},
        {"default_window", {scene.window->x, scene.window->y}},
        {"data", data.text},
        {"labels", data.labels > 0 ? json(data.labels) : json(nullptr)},
        {"modality", loaded.info.modality},
        {"patient_frame", loaded.info.patientFrame},
        {"files", loaded.info.files},
        {"notes", loaded.info.notes},
        {"load_ms", loaded.info.loadMs},
        {"peak_rss_growth_bytes", loaded.info.peakRssDeltaBytes},
    };
    json percentiles = json::object();
    for (const auto& [fraction, value] : histogram.percentiles) percentiles["p" + number(fraction * 100)] = value;
    out["histogram"]["percentiles"] = percentiles;
    out["rescale"] = loaded.info.rescale ? json{{"slope", loaded.info.rescale->x},
                                                {"intercept", loaded.info.rescale->y},
                                                {"source", loaded.info.rescaleSource}}
                                         : json(nullptr);
    out["peak_over_volume"] = peakOverVolume;
    std::printf("%s\n", out.dump(2).c_str());
    return 0;
  }
  std::printf("file         %s\n", scene.volume.file.string().c_str());
  std::printf("format       %s%s\n", loaded.info.format.c_str(),
              loaded.info.files > 1 ? concat(", ", loaded.info.files, " files").c_str() : "");
  std::printf("dimensions   %d x %d x %d (%zu voxels)\n", d.x, d.y, d.z, volume.voxelCount());
  std::printf("type         %s in memory, %s in the file", std::string(voxelTypeName(volume.type())).c_str(),
              loaded.info.fileType.c_str());
  if (loaded.info.components > 1) std::printf(", component %d of %d", loaded.info.component, loaded.info.components);
  std::printf("\n");
  if (loaded.info.rescale)
    std::printf("rescale      value = stored * %s + %s%s\n", number(loaded.info.rescale->x).c_str(),
                number(loaded.info.rescale->y).c_str(),
                loaded.info.rescaleSource.empty() ? "" : (" (" + loaded.info.rescaleSource + ")").c_str());
  if (!loaded.info.modality.empty()) std::printf("modality     %s\n", loaded.info.modality.c_str());
  std::printf("spacing      %s\n", triple(volume.spacing).c_str());
  std::printf("origin       %s (corner of voxel 0; its centre is %s)\n", triple(volume.origin).c_str(),
              triple(volume.origin + a * glm::dvec3(0.5)).c_str());
  std::printf("direction    [%s] [%s] [%s] (columns: the index axes)\n", triple(volume.direction[0]).c_str(),
              triple(volume.direction[1]).c_str(), triple(volume.direction[2]).c_str());
  std::printf("world        %s\n", loaded.info.patientFrame ? "patient axes, LPS: +x left, +y posterior, +z superior"
                                                            : "plain axes (no patient orientation in the header)");
  std::printf("bounds       %s .. %s\n", triple(lo).c_str(), triple(hi).c_str());
  std::printf("values       %s .. %s\n", number(range.min).c_str(), number(range.max).c_str());
  std::printf("non-finite   %zu NaN/Inf voxels%s\n", loaded.nonFiniteVoxels,
              loaded.nonFiniteVoxels ? " (treated as empty)" : "");
  std::printf("memory       %s%s\n", bytesText(double(memory)).c_str(),
              volume.isSparse() ? concat(" (sparse: ", volume.storedBlockCount(), " blocks of ", Volume::kSparseBlock,
                                         "^3 stored, ", "the rest constant)")
                                      .c_str()
                                : "");
  std::printf("histogram    %s\n", summary.c_str());
  std::printf("data         %s\n", data.text.c_str());
  std::printf("window       %s .. %s (default for rendering)\n", number(scene.window->x).c_str(),
              number(scene.window->y).c_str());
  std::printf("load         %.1f ms, peak memory +%s (%.2fx the volume)\n", loaded.info.loadMs,
              bytesText(double(loaded.info.peakRssDeltaBytes)).c_str(), peakOverVolume);
  for (const std::string& note : loaded.info.notes) std::printf("note         %s\n", note.c_str());
  return 0;
}

}  // namespace voltra::app
