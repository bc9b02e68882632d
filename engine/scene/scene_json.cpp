#include "scene/scene_json.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>

#include "core/error.hpp"
#include "scene/animation_json.hpp"
#include "scene/geometry_json.hpp"
#include "scene/json_reader.hpp"
#include "scene/presets.hpp"

namespace voltra {
namespace {

// The types a raw file may store, and what each becomes in memory (engine/io converts).
struct RawTypeName {
  const char* name;
  VoxelType storage;
};
constexpr RawTypeName kRawTypes[] = {{"uint8", VoxelType::kUint8},     {"int8", VoxelType::kInt16},
                                     {"uint16", VoxelType::kUint16},   {"int16", VoxelType::kInt16},
                                     {"uint32", VoxelType::kFloat32},  {"int32", VoxelType::kFloat32},
                                     {"float32", VoxelType::kFloat32}, {"float64", VoxelType::kFloat32}};

glm::ivec3 parseDims(ObjectReader& reader, const std::string& key, glm::dvec3 fallback) {
  const glm::dvec3 dims = reader.vector<3>(key, fallback);
  glm::ivec3 out;
  for (int i = 0; i < 3; ++i) {
    const std::string path = reader.child(key) + "[" + std::to_string(i) + "]";
    require(dims[i] == std::floor(dims[i]), path, "expected an integer");
    require(dims[i] >= 1.0, path, "dimensions must be at least 1, got " + std::to_string(int64_t(dims[i])));
    require(dims[i] <= 1048576.0, path, "dimension above 2^20");
    out[i] = int(dims[i]);
  }
  return out;
}

VolumeSource parseVolume(ObjectReader reader, const std::filesystem::path& baseDirectory) {
  VolumeSource source;
  const bool generated = reader.has("generate");
  const bool file = reader.has("file");
  if (generated == file) fail("volume: give exactly one of \"file\" and \"generate\"");
  if (reader.has("spacing")) {
    source.spacing = reader.vector<3>("spacing", glm::dvec3(1.0));
    for (int i = 0; i < 3; ++i) require((*source.spacing)[i] > 0.0, reader.child("spacing"), "components must be > 0");
  }
  if (reader.has("origin")) source.origin = reader.vector<3>("origin", glm::dvec3(0.0));
  if (reader.has("direction")) {
    const json& columns = reader.raw("direction");
    const std::string path = reader.child("direction");
    if (!columns.is_array() || columns.size() != 3)
      fail(path, ": expected 3 columns of 3 numbers (the index axes in world space)");
    glm::dmat3 direction;
    for (int c = 0; c < 3; ++c)
      direction[c] = ObjectReader::vectorValue<3>(columns[c], path + "[" + std::to_string(c) + "]");
    require(std::abs(glm::determinant(direction)) > 1e-12, path, "the columns are degenerate (determinant 0)");
    source.direction = direction;
  }
  if (file) {
    source.file = reader.string("file", "");
    require(!source.file.empty(), reader.child("file"), "must not be empty");
    if (source.file.is_relative()) source.file = baseDirectory / source.file;
    // dims and type make the file headerless raw; they come together.
    const bool hasDims = reader.has("dims"), hasType = reader.has("type");
    if (hasType && !hasDims) fail(reader.child("dims"), ": missing (a raw file with volume.type needs its dimensions)");
    if (hasDims && !hasType) fail(reader.child("type"), ": missing (a raw file needs its voxel type)");
    if (hasDims) {
      source.dims = parseDims(reader, "dims", glm::dvec3(1.0));
      const std::string typeName = reader.string("type", "");
      std::string names;
      for (const RawTypeName& type : kRawTypes) {
        if (typeName == type.name) {
          source.rawType = type.name;
          source.type = type.storage;
        }
        names += std::string(names.empty() ? "" : ", ") + "\"" + type.name + "\"";
      }
      if (source.rawType.empty()) fail(reader.child("type"), ": \"", typeName, "\" is not one of ", names);
    }
    if (reader.has("endianness")) {
      const std::string endianness = reader.string("endianness", "");
      require(endianness == "little" || endianness == "big", reader.child("endianness"),
              "\"" + endianness + "\" is not one of \"little\", \"big\"");
      source.bigEndian = endianness == "big";
    }
    if (reader.has("header_bytes")) {
      const double bytes = reader.requireNumber("header_bytes");
      require(bytes >= 0.0 && bytes == std::floor(bytes) && bytes <= 9007199254740992.0, reader.child("header_bytes"),
              "expected a byte count (an integer >= 0)");
      source.headerBytes = uint64_t(bytes);
    }
    if (reader.has("component")) {
      source.component = reader.integer("component", 0);
      require(*source.component >= 0, reader.child("component"), "must be >= 0");
    }
    source.modality = reader.string("modality", "");
    if (reader.has("patient_frame")) source.patientFrame = reader.boolean("patient_frame", false);
  } else {
    for (const char* key : {"endianness", "header_bytes", "component", "modality", "patient_frame", "dims"}) {
      if (reader.has(key)) fail(reader.child(key), ": only for volume files (a generated volume has \"size\")");
    }
    source.generator = reader.string("generate", "");
    source.value = reader.number("value", 1.0);
    const std::string typeName = reader.string("type", "float32");
    const auto type = parseVoxelType(typeName);
    if (!type)
      fail(reader.child("type"), ": \"", typeName, "\" is not one of \"uint8\", \"uint16\", \"int16\", \"float32\"");
    source.type = *type;
    source.dims = parseDims(reader, "size", glm::dvec3(64.0));
  }
  reader.finish();
  return source;
}

// A transfer function and the window that comes with it: a preset's (raw data units),
// which applies where the scene sets no window; none for explicit points.
struct ParsedTransfer {
  TransferFunction function;
  std::optional<glm::dvec2> window;
};

ParsedTransfer parseTransferFunction(ObjectReader reader) {
  const bool preset = reader.has("preset"), points = reader.has("points");
  if (preset && points) {
    fail(reader.child("preset"), " and ", reader.child("points"),
         ": give one, not both (a preset brings its own points; "
         "--set 'transfer_function={\"preset\": \"NAME\"}' replaces a scene's points)");
  }
  if (preset) {
    const std::string name = reader.string("preset", "");
    const TransferPreset* found = findTransferPreset(name);
    if (!found) fail(reader.child("preset"), ": \"", name, "\" is not a preset; presets: ", transferPresetNames());
    reader.finish();
    return {found->function, found->window};
  }
  if (!points) fail(reader.child("points"), ": missing (or name a \"preset\")");
  TransferFunction function = parseTransferPoints(reader.raw("points"), reader.child("points"));
  reader.finish();
  return {std::move(function), std::nullopt};
}

}  // namespace

TransferFunction parseTransferPoints(const nlohmann::json& points, const std::string& path) {
  if (!points.is_array() || points.empty()) fail(path, ": expected a non-empty array of [value, r, g, b, a]");
  std::vector<ControlPoint> controlPoints;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string pointPath = path + "[" + std::to_string(i) + "]";
    const json& point = points[i];
    if (!point.is_array() || point.size() != 5)
      fail(pointPath, ": expected [value, r, g, b, a], got ", describe(point));
    ControlPoint cp;
    cp.value = ObjectReader::numberValue(point[0], pointPath);
    for (int c = 0; c < 4; ++c) cp.rgba[c] = ObjectReader::numberValue(point[c + 1], pointPath);
    controlPoints.push_back(cp);
  }
  try {
    return TransferFunction(std::move(controlPoints));
  } catch (const Error& error) {
    fail(path, ": ", error.what());
  }
}

nlohmann::json loadSceneDocument(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) fail("scene file '", file.string(), "' does not exist");
  if (std::filesystem::is_directory(file, ec)) fail("scene file '", file.string(), "' is a directory");
  std::ifstream in(file);
  if (!in) fail("cannot open scene file '", file.string(), "'");
  try {
    return json::parse(in);
  } catch (const json::parse_error& error) {
    fail("scene file '", file.string(), "' is not valid JSON: ", error.what());
  }
}

nlohmann::json demoSceneDocument() {
  return json::parse(R"({
    "volume": {"generate": "blobs", "size": [128, 128, 128]},
    "mode": "composite",
    "step": 0.5,
    "transfer_function": {"points": [
      [0.00, 0.10, 0.20, 0.50, 0.000],
      [0.22, 0.10, 0.30, 0.80, 0.000],
      [0.34, 0.20, 0.55, 1.00, 0.015],
      [0.50, 0.95, 0.85, 0.40, 0.060],
      [0.70, 1.00, 0.45, 0.15, 0.350],
      [1.00, 1.00, 0.95, 0.85, 0.800]]},
    "camera": {"projection": "perspective", "eye": [215.0, 160.0, 270.0], "target": [64, 64, 64], "fov_deg": 32},
    "shading": {"ka": 0.25, "kd": 0.7, "ks": 0.35, "shininess": 24},
    "image": {"width": 512, "height": 512, "background": [0.04, 0.04, 0.06, 1.0]}
  })");
}

void applyOverride(nlohmann::json& document, const std::string& assignment) {
  const auto equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0) fail("--set '", assignment, "': expected key=value");
  const std::string key = assignment.substr(0, equals);
  const std::string text = assignment.substr(equals + 1);
  json value;
  try {
    value = json::parse(text);
  } catch (const json::parse_error&) {
    value = text;  // a bare word is a string: mode=mip
  }
  json* node = &document;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty()) fail("--set '", assignment, "': empty key component");
    if (!node->is_object()) fail("--set '", assignment, "': '", key.substr(0, start - 1), "' is not an object");
    if (dot == std::string::npos) {
      (*node)[part] = value;
      return;
    }
    node = &(*node)[part];
    if (node->is_null()) *node = json::object();
    start = dot + 1;
  }
}

void applySceneOverride(nlohmann::json& document, const std::string& assignment) {
  // The keys of "volume" (parseVolume) are not scene keys, so a bare one is unambiguous.
  static const std::set<std::string> volumeKeys = {
      "file",         "generate",  "size",     "value",         "dims",    "type",   "endianness",
      "header_bytes", "component", "modality", "patient_frame", "spacing", "origin", "direction"};
  const std::string first = assignment.substr(0, std::min(assignment.find('='), assignment.find('.')));
  applyOverride(document, volumeKeys.count(first) ? "volume." + assignment : assignment);
}

Scene parseScene(const nlohmann::json& document, const std::filesystem::path& baseDirectory) {
  ObjectReader root(document, "");
  Scene scene;
  if (!root.has("volume")) fail("volume: missing");
  scene.volume = parseVolume(ObjectReader(root.raw("volume"), "volume"), baseDirectory);
  if (root.has("window")) {
    scene.window = ObjectReader::vectorValue<2>(root.raw("window"), "window");
    const glm::dvec2 w = *scene.window;
    if (w.y == w.x) fail("window: [", w.x, ", ", w.y, "] has zero width, which maps nothing; lo must be below hi");
    if (w.y < w.x) fail("window: [", w.x, ", ", w.y, "] is reversed; lo must be below hi");
  }
  scene.mode = root.choice("mode", scene.mode);
  scene.given.iso = root.has("iso");
  scene.iso = root.number("iso", scene.iso);
  require(scene.iso >= 0.0 && scene.iso <= 1.0, "iso", "must be a windowed value in [0, 1]");
  scene.step = root.number("step", scene.step);
  require(scene.step > 0.0, "step", "must be > 0 voxels");
  require(scene.step <= 1e6, "step", "must be at most 1e6 voxels");
  scene.given.interpolation = root.has("interpolation");
  scene.interpolation = root.choice("interpolation", scene.interpolation);
  if (root.has("labels")) {
    const json& labels = root.raw("labels");
    if (labels.is_boolean()) {
      scene.labels = labels.get<bool>();
    } else if (!labels.is_string() || labels.get<std::string>() != "auto") {
      fail("labels: expected true, false or \"auto\", got ", labels.is_string() ? labels.dump() : describe(labels));
    }
  }
  scene.jitter = root.boolean("jitter", scene.jitter);
  const int seed = root.integer("jitter_seed", 0);
  require(seed >= 0, "jitter_seed", "must be >= 0");
  scene.jitterSeed = uint32_t(seed);
  if (root.has("early_termination")) {
    const json& et = root.raw("early_termination");
    scene.earlyTerminationAuto = et.is_string() && et.get<std::string>() == "auto";
    if (et.is_string()) {
      require(scene.earlyTerminationAuto, "early_termination",
              "must be a threshold in (0, 1], true, false or \"auto\"");
      scene.earlyTermination = kDefaultEarlyTermination;
    } else if (et.is_boolean()) {
      scene.earlyTermination = et.get<bool>() ? std::optional<double>(kDefaultEarlyTermination) : std::nullopt;
    } else {
      scene.earlyTermination = ObjectReader::numberValue(et, "early_termination");
      require(*scene.earlyTermination > 0.0 && *scene.earlyTermination <= 1.0, "early_termination",
              "threshold must be in (0, 1], or false");
    }
  }
  if (root.has("transfer_function")) {
    ParsedTransfer transfer = parseTransferFunction(ObjectReader(root.raw("transfer_function"), "transfer_function"));
    scene.transferFunction = std::move(transfer.function);
    scene.given.transferFunction = true;
    // A preset's window (Hounsfield units) is for CT data, and the scene's own wins: both
    // are for resolveDefaults to decide.
    scene.presetWindow = transfer.window;
  }
  if (root.has("camera")) {
    ObjectReader camera(root.raw("camera"), "camera");
    scene.camera.projection = camera.choice("projection", scene.camera.projection);
    if (camera.has("eye")) scene.camera.eye = camera.vector<3>("eye", {});
    if (camera.has("target")) scene.camera.target = camera.vector<3>("target", {});
    if (camera.has("up")) {
      scene.camera.up = camera.vector<3>("up", {});
      require(glm::length(*scene.camera.up) > 0.0, "camera.up", "must not be zero");
    }
    scene.camera.fovDeg = camera.number("fov_deg", scene.camera.fovDeg);
    require(scene.camera.fovDeg > 0.0 && scene.camera.fovDeg < 180.0, "camera.fov_deg", "must be in (0, 180)");
    if (camera.has("ortho_height")) {
      scene.camera.orthoHeight = camera.requireNumber("ortho_height");
      require(*scene.camera.orthoHeight > 0.0, "camera.ortho_height", "must be > 0");
    }
    camera.finish();
  }
  if (root.has("light")) {
    ObjectReader light(root.raw("light"), "light");
    scene.light.type = light.choice("type", scene.light.type);
    scene.light.direction = light.vector<3>("direction", scene.light.direction);
    require(glm::length(scene.light.direction) > 0.0, "light.direction", "must not be zero");
    scene.light.direction = glm::normalize(scene.light.direction);
    light.finish();
  }
  if (root.has("shading")) {
    const json& shading = root.raw("shading");
    scene.given.shading = !shading.is_null();
    if (shading.is_boolean()) {
      scene.shading.enabled = shading.get<bool>();
    } else if (!shading.is_null()) {
      ObjectReader reader(shading, "shading");
      scene.shading.enabled = reader.boolean("enabled", true);
      scene.shading.ka = reader.number("ka", scene.shading.ka);
      scene.shading.kd = reader.number("kd", scene.shading.kd);
      scene.shading.ks = reader.number("ks", scene.shading.ks);
      scene.shading.shininess = reader.number("shininess", scene.shading.shininess);
      for (const char* key : {"ka", "kd", "ks"}) {
        const double v = key[1] == 'a' ? scene.shading.ka : key[1] == 'd' ? scene.shading.kd : scene.shading.ks;
        require(v >= 0.0, std::string("shading.") + key, "must be >= 0");
      }
      require(scene.shading.shininess > 0.0, "shading.shininess", "must be > 0");
      reader.finish();
    }
  }
  if (root.has("image")) {
    ObjectReader image(root.raw("image"), "image");
    scene.image.width = image.integer("width", scene.image.width);
    scene.image.height = image.integer("height", scene.image.height);
    require(scene.image.width >= 1 && scene.image.width <= 16384, "image.width", "must be in [1, 16384]");
    require(scene.image.height >= 1 && scene.image.height <= 16384, "image.height", "must be in [1, 16384]");
    scene.image.background = image.vector<4>("background", scene.image.background);
    for (int i = 0; i < 4; ++i) {
      require(scene.image.background[i] >= 0.0 && scene.image.background[i] <= 1.0, "image.background",
              "components must be in [0, 1]");
    }
    image.finish();
  }
  scene.classification = root.choice("classification", scene.classification);
  scene.gradient = root.choice("gradient", scene.gradient);
  scene.gradientOpacity = root.number("gradient_opacity", 0.0);
  require(scene.gradientOpacity >= 0.0, "gradient_opacity", "must be >= 0 (0 turns it off)");
  if (root.has("brick_size")) {
    const json& size = root.raw("brick_size");
    if (size.is_string()) {
      require(size.get<std::string>() == "auto", "brick_size", "must be \"auto\" or a power of two in [8, 256]");
      scene.brickSize.reset();
    } else {
      const int bricks = root.integer("brick_size", 32);
      require(bricks >= 8 && bricks <= 256 && (bricks & (bricks - 1)) == 0, "brick_size",
              "must be \"auto\" or a power of two in [8, 256]");
      scene.brickSize = bricks;
    }
  }
  scene.emptySpaceSkipping = root.boolean("empty_space_skipping", scene.emptySpaceSkipping);
  if (root.has("tile")) {
    const glm::dvec2 tile = ObjectReader::vectorValue<2>(root.raw("tile"), "tile");
    require(tile.x >= 1 && tile.y >= 1 && tile.x * tile.y <= 1024 && tile == glm::floor(tile), "tile",
            "must be two integers >= 1 with a product of at most 1024");
    scene.tile = glm::ivec2(tile);
  }
  scene.given.lutSize = root.has("lut_size");
  scene.lutSize = root.integer("lut_size", scene.lutSize);
  require(scene.lutSize >= 2 && scene.lutSize <= kMaxLutSize, "lut_size", "must be in [2, 16384]");
  scene.transferEvaluation = root.choice("transfer_evaluation", scene.transferEvaluation);
  scene.valueAtlas = root.choice("value_atlas", scene.valueAtlas);
  scene.atlasSlots = root.choice("atlas_slots", scene.atlasSlots);
  scene.preintegrationSize = root.integer("preintegration_size", scene.preintegrationSize);
  require(scene.preintegrationSize >= kMinPreintegrationSize && scene.preintegrationSize <= kMaxPreintegrationSize,
          "preintegration_size", "must be in [16, 1024]");
  parseGeometry(root, scene, baseDirectory);
  parseAnimation(root, scene);
  if (scene.hasSplats() && scene.mode != BlendMode::kComposite) {
    fail("render_mode \"", nameOf(scene.renderMode), "\" draws composite volume rendering; mode \"", nameOf(scene.mode),
         "\" does not apply to splats");
  }
  root.finish();
  return scene;
}

nlohmann::json sceneToJson(const Scene& scene) {
  auto vec = [](auto v) {
    json array = json::array();
    for (int i = 0; i < v.length(); ++i) array.push_back(v[i]);
    return array;
  };
  json volume;
  const VolumeSource& source = scene.volume;
  if (source.isGenerated()) {
    volume = {{"generate", source.generator},
              {"size", vec(source.dims)},
              {"value", source.value},
              {"type", std::string(voxelTypeName(source.type))}};
  } else {
    volume = {{"file", source.file.string()}};
    if (source.isRaw()) {
      volume["dims"] = vec(source.dims);
      volume["type"] = source.rawType;
    }
    if (source.bigEndian) volume["endianness"] = *source.bigEndian ? "big" : "little";
    if (source.headerBytes) volume["header_bytes"] = *source.headerBytes;
    if (source.component) volume["component"] = *source.component;
    if (!source.modality.empty()) volume["modality"] = source.modality;
    if (source.patientFrame) volume["patient_frame"] = *source.patientFrame;
  }
  if (source.spacing) volume["spacing"] = vec(*source.spacing);
  if (source.origin) volume["origin"] = vec(*source.origin);
  if (source.direction)
    volume["direction"] = {vec((*source.direction)[0]), vec((*source.direction)[1]), vec((*source.direction)[2])};
  json points = json::array();
  for (const auto& p : scene.transferFunction.points())
    points.push_back({p.value, p.rgba.r, p.rgba.g, p.rgba.b, p.rgba.a});
  json out = {
      {"volume", volume},
      {"mode", nameOf(scene.mode)},
      {"iso", scene.iso},
      {"step", scene.step},
      {"interpolation", nameOf(scene.interpolation)},
      {"labels", scene.labels ? json(*scene.labels) : json("auto")},
      {"jitter", scene.jitter},
      {"jitter_seed", scene.jitterSeed},
      {"early_termination", scene.earlyTerminationAuto ? json("auto")
                            : scene.earlyTermination   ? json(*scene.earlyTermination)
                                                       : json(false)},
      {"transfer_function", {{"points", points}}},
      {"light", {{"type", nameOf(scene.light.type)}, {"direction", vec(scene.light.direction)}}},
      {"shading", scene.shading.enabled ? json{{"ka", scene.shading.ka},
                                               {"kd", scene.shading.kd},
                                               {"ks", scene.shading.ks},
                                               {"shininess", scene.shading.shininess}}
                                        : json(false)},
      {"image",
       {{"width", scene.image.width}, {"height", scene.image.height}, {"background", vec(scene.image.background)}}},
      {"classification", nameOf(scene.classification)},
      {"gradient", nameOf(scene.gradient)},
      {"gradient_opacity", scene.gradientOpacity},
      {"brick_size", scene.brickSize ? json(*scene.brickSize) : json("auto")},
      {"empty_space_skipping", scene.emptySpaceSkipping},
      {"tile", vec(scene.tile)},
      {"lut_size", scene.lutSize},
      {"transfer_evaluation", nameOf(scene.transferEvaluation)},
      {"value_atlas", nameOf(scene.valueAtlas)},
      {"atlas_slots", nameOf(scene.atlasSlots)},
      {"preintegration_size", scene.preintegrationSize},
  };
  if (scene.window) out["window"] = vec(*scene.window);
  json camera = {{"projection", nameOf(scene.camera.projection)}, {"fov_deg", scene.camera.fovDeg}};
  if (scene.camera.up) camera["up"] = vec(*scene.camera.up);
  if (scene.camera.eye) camera["eye"] = vec(*scene.camera.eye);
  if (scene.camera.target) camera["target"] = vec(*scene.camera.target);
  if (scene.camera.orthoHeight) camera["ortho_height"] = *scene.camera.orthoHeight;
  out["camera"] = camera;
  writeGeometry(scene, out);
  writeAnimation(scene, out);
  return out;
}

}  // namespace voltra
