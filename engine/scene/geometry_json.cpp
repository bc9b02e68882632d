#include "scene/geometry_json.hpp"

#include "core/error.hpp"

namespace voltra {
namespace {

glm::dvec4 parseColor(const json& value, const std::string& path) {
  const glm::dvec4 color = ObjectReader::vectorValue<4>(value, path);
  for (int i = 0; i < 4; ++i) require(color[i] >= 0.0 && color[i] <= 1.0, path, "components must be in [0, 1]");
  return color;
}

}  // namespace

std::vector<Polyline> parsePolylines(const json& lines, const std::string& path) {
  if (!lines.is_array()) fail(path, ": expected an array of polylines, got ", describe(lines));
  std::vector<Polyline> polylines;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string linePath = path + "[" + std::to_string(i) + "]";
    ObjectReader reader(lines[i], linePath);
    if (!reader.has("points")) fail(reader.child("points"), ": missing");
    const json& points = reader.raw("points");
    if (!points.is_array()) fail(reader.child("points"), ": expected an array of [x, y, z], got ", describe(points));
    Polyline polyline;
    for (std::size_t p = 0; p < points.size(); ++p) {
      polyline.points.push_back(
          ObjectReader::vectorValue<3>(points[p], reader.child("points") + "[" + std::to_string(p) + "]"));
    }
    if (reader.has("color")) polyline.color = parseColor(reader.raw("color"), reader.child("color"));
    reader.finish();
    polylines.push_back(std::move(polyline));
  }
  return polylines;
}

namespace {

void parseLines(ObjectReader reader, Scene& scene, const std::filesystem::path& baseDirectory) {
  LineSettings& lines = scene.lines;
  const bool inline_ = reader.has("polylines"), file = reader.has("file");
  if (inline_ == file) fail(reader.child("polylines"), ": give exactly one of \"polylines\" and \"file\"");
  if (file) {
    std::filesystem::path path = reader.string("file", "");
    require(!path.empty(), reader.child("file"), "must not be empty");
    if (path.is_relative()) path = baseDirectory / path;
    lines.file = path;  // read by io::loadSceneLines, as the volume is read by io::loadVolume
    lines.polylines.clear();
  } else {
    lines.file.reset();
    lines.polylines = parsePolylines(reader.raw("polylines"), reader.child("polylines"));
  }
  if (reader.has("color")) {
    const json& color = reader.raw("color");
    lines.colorByValue = color.is_string();
    if (color.is_string()) {
      require(color.get<std::string>() == "by_value", reader.child("color"),
              "must be [r, g, b, a] or \"by_value\" (the transfer function's colour at the volume's value)");
    } else {
      lines.color = parseColor(color, reader.child("color"));
    }
  }
  lines.opacity = reader.number("opacity", lines.opacity);
  require(lines.opacity > 0.0 && lines.opacity <= 1.0, reader.child("opacity"), "must be in (0, 1]");
  lines.width = reader.number("width", lines.width);
  require(lines.width > 0.0 && lines.width <= 64.0, reader.child("width"), "must be in (0, 64] pixels");
  lines.rasterization = reader.choice("rasterization", lines.rasterization);
  lines.lit = reader.boolean("lit", lines.lit);
  lines.diffuseExponent = reader.number("diffuse_exponent", lines.diffuseExponent);
  require(lines.diffuseExponent > 0.0, reader.child("diffuse_exponent"), "must be > 0");
  reader.finish();
}

}  // namespace

void parseGeometry(ObjectReader& root, Scene& scene, const std::filesystem::path& baseDirectory) {
  // A transition (the key `animation`) is a hybrid of raycast and splats unless told otherwise.
  if (root.has("animation")) scene.renderMode = RenderMode::kHybrid;
  scene.renderMode = root.choice("render_mode", scene.renderMode);
  const std::string renderMode(nameOf(scene.renderMode));
  if (root.has("hybrid")) {
    require(scene.renderMode == RenderMode::kHybrid, "hybrid",
            "applies to render_mode \"hybrid\" (render_mode is \"" + renderMode + "\")");
    ObjectReader hybrid(root.raw("hybrid"), "hybrid");
    scene.hybrid.axis = hybrid.choice("axis", scene.hybrid.axis);
    scene.hybrid.index = hybrid.integer("index", scene.hybrid.index);
    require(scene.hybrid.index >= 0, "hybrid.index", "must be >= 0 (a voxel plane of the volume)");
    hybrid.finish();
  }
  if (root.has("splats")) {
    require(scene.hasSplats(), "splats",
            "applies to render_mode \"splats\" or \"hybrid\" (render_mode is \"" + renderMode + "\")");
    ObjectReader splats(root.raw("splats"), "splats");
    scene.splats.kernel = splats.choice("kernel", scene.splats.kernel);
    scene.splats.blend = splats.choice("blend", scene.splats.blend);
    scene.splats.size = splats.number("size", scene.splats.size);
    scene.splats.reuseArrived = splats.boolean("reuse_arrived", scene.splats.reuseArrived);
    scene.splats.stacks = splats.boolean("stacks", scene.splats.stacks);
    if (splats.has("budget")) {
      scene.splats.budget = splats.integer("budget", 1);
      require(*scene.splats.budget >= 1, "splats.budget", "must be >= 1 (splats drawn per frame)");
    }
    require(scene.splats.size > 0.0 && scene.splats.size <= 64.0, "splats.size", "must be in (0, 64]");
    splats.finish();
  }
  if (root.has("lines")) parseLines(ObjectReader(root.raw("lines"), "lines"), scene, baseDirectory);
  scene.compositing = root.choice("compositing", scene.compositing);
  if (scene.hasSplats() && scene.splats.blend == SplatBlend::kWeightedOit &&
      scene.compositing == GeometryCompositing::kOver && scene.hasRaycast()) {
    fail(
        "splats.blend \"weighted_oit\" does not apply with compositing \"over\" (its sums have no depth to test "
        "against the raycast: use \"in_ray\", or blend \"sorted\")");
  }
}

void writeGeometry(const Scene& scene, nlohmann::json& out) {
  auto vec = [](auto v) {
    json array = json::array();
    for (int i = 0; i < v.length(); ++i) array.push_back(v[i]);
    return array;
  };
  out["render_mode"] = nameOf(scene.renderMode);
  if (scene.renderMode == RenderMode::kHybrid) {
    out["hybrid"] = {{"axis", nameOf(scene.hybrid.axis)}, {"index", scene.hybrid.index}};
  }
  if (scene.hasSplats()) {
    out["splats"] = {{"kernel", nameOf(scene.splats.kernel)},
                     {"blend", nameOf(scene.splats.blend)},
                     {"size", scene.splats.size},
                     {"reuse_arrived", scene.splats.reuseArrived},
                     {"stacks", scene.splats.stacks}};
    if (scene.splats.budget) out["splats"]["budget"] = *scene.splats.budget;
  }
  if (scene.hasLines() || scene.lines.file) {
    json lines = {{"color", scene.lines.colorByValue ? json("by_value") : vec(scene.lines.color)},
                  {"opacity", scene.lines.opacity},
                  {"width", scene.lines.width},
                  {"rasterization", nameOf(scene.lines.rasterization)},
                  {"lit", scene.lines.lit},
                  {"diffuse_exponent", scene.lines.diffuseExponent}};
    if (scene.lines.file) {
      lines["file"] = scene.lines.file->string();  // a file's points stay in the file
    } else {
      json polylines = json::array();
      for (const Polyline& line : scene.lines.polylines) {
        json points = json::array();
        for (const glm::dvec3& p : line.points) points.push_back(vec(p));
        json entry = {{"points", points}};
        if (line.color) entry["color"] = vec(*line.color);
        polylines.push_back(entry);
      }
      lines["polylines"] = polylines;
    }
    out["lines"] = lines;
  }
  out["compositing"] = nameOf(scene.compositing);
}

}  // namespace voltra
