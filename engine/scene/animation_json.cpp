#include "scene/animation_json.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace voltra {
namespace {

void parseDelay(ObjectReader reader, DelaySettings& delay) {
  delay.attribute = reader.choice("attribute", delay.attribute);
  delay.order = reader.choice("order", delay.order);
  if (reader.has("value")) {
    const json& value = reader.raw("value");
    if (value.is_string()) {
      if (value.get<std::string>() != "optimal")
        fail(reader.child("value"), ": \"", value.get<std::string>(), "\" is not \"optimal\" or a number");
      delay.value.reset();
    } else {
      delay.value = ObjectReader::numberValue(value, reader.child("value"));
      require(*delay.value >= 0.0 && *delay.value <= 4294967295.0, reader.child("value"), "must be in [0, 2^32 - 1]");
    }
  }
  const int minSteps = reader.integer("min_steps", int(delay.minSteps));
  require(minSteps >= 2 && minSteps <= int(kTransitionSteps), reader.child("min_steps"), "must be in [2, 2^24]");
  delay.minSteps = uint32_t(minSteps);
  reader.finish();
}

void parsePtf(ObjectReader& reader, AnimationSettings& animation) {
  const json& value = reader.raw("ptf");
  const std::string path = reader.child("ptf");
  if (value.is_string()) {
    const auto kind = valueNamed<PtfKind>(value.get<std::string>());
    if (!kind || *kind == PtfKind::kPoints)
      fail(path, ": \"", value.get<std::string>(), "\" is not \"identity\", \"cdf\" or {\"points\": [[t, t'], ...]}");
    animation.ptf = *kind;
    return;
  }
  ObjectReader ptf(value, path);
  if (!ptf.has("points")) fail(ptf.child("points"), ": missing");
  const json& points = ptf.raw("points");
  if (!points.is_array()) fail(ptf.child("points"), ": expected an array of [t, t'], got ", describe(points));
  animation.ptfPoints.clear();
  for (std::size_t i = 0; i < points.size(); ++i)
    animation.ptfPoints.push_back(
        ObjectReader::vectorValue<2>(points[i], ptf.child("points") + "[" + std::to_string(i) + "]"));
  animation.ptf = PtfKind::kPoints;
  ptf.finish();
}

// The 2D histogram's normalized coordinates (u, v) in [0, 1]^2 (animation_settings.hpp):
// bounds beyond it are allowed (they hold what lies on the border), none may be empty.
HistogramRegion parseHistogramRegion(const json& value, const std::string& path) {
  ObjectReader reader(value, path);
  if (reader.has("rectangle") == reader.has("disc"))
    fail(path, ": the region is one of \"rectangle\" {min, max} or \"disc\" {centre, radius}");
  HistogramRegion region;
  if (reader.has("rectangle")) {
    ObjectReader rectangle(reader.raw("rectangle"), reader.child("rectangle"));
    if (!rectangle.has("min") || !rectangle.has("max"))
      fail(rectangle.child(rectangle.has("min") ? "max" : "min"), ": missing");
    HistogramRectangle r{rectangle.vector<2>("min", {}), rectangle.vector<2>("max", {})};
    require(glm::all(glm::lessThanEqual(r.min, r.max)), rectangle.child("min"),
            "must not exceed max on either axis ([intensity, gradient] in the 2D histogram's [0, 1] coordinates)");
    rectangle.finish();
    region = r;
  } else {
    ObjectReader disc(reader.raw("disc"), reader.child("disc"));
    if (!disc.has("centre")) fail(disc.child("centre"), ": missing");
    HistogramDisc d{disc.vector<2>("centre", {}), disc.requireNumber("radius")};
    require(d.radius > 0.0, disc.child("radius"), "must be > 0 (in the 2D histogram's [0, 1] coordinates)");
    disc.finish();
    region = d;
  }
  reader.finish();
  return region;
}

// `histogram` is a trajectories.select key only: the animated set's own m_max scales the
// gradient axis, so animation.select cannot be defined by it.
void parseSelection(ObjectReader reader, VoxelSelection& selection, bool histogramAllowed) {
  if (reader.has("histogram")) {
    if (!histogramAllowed)
      fail(reader.child("histogram"), ": a 2D-histogram region selects trajectories (trajectories.select) only");
    selection.histogram = parseHistogramRegion(reader.raw("histogram"), reader.child("histogram"));
  }
  if (reader.has("window")) {
    const glm::dvec2 window = ObjectReader::vectorValue<2>(reader.raw("window"), reader.child("window"));
    require(window.x <= window.y, reader.child("window"), "must be [lo, hi] with lo <= hi");
    selection.window = window;
  }
  if (reader.has("sphere")) {
    ObjectReader sphere(reader.raw("sphere"), reader.child("sphere"));
    VoxelSelection::Sphere s;
    s.centre = sphere.vector<3>("centre", s.centre);
    s.diameter = sphere.requireNumber("diameter");
    require(s.diameter > 0.0, sphere.child("diameter"), "must be > 0 (world units)");
    sphere.finish();
    selection.sphere = s;
  }
  if (reader.has("box")) {
    ObjectReader box(reader.raw("box"), reader.child("box"));
    if (!box.has("min") || !box.has("max")) fail(box.child(box.has("min") ? "max" : "min"), ": missing");
    VoxelSelection::Box b{box.vector<3>("min", {}), box.vector<3>("max", {})};
    require(glm::all(glm::lessThanEqual(b.min, b.max)), box.child("min"), "must not exceed max on any axis");
    box.finish();
    selection.box = b;
  }
  reader.finish();
}

void parseBins(ObjectReader reader, AnimationSettings& animation) {
  animation.intensityBins = reader.integer("intensity", animation.intensityBins);
  require(animation.intensityBins >= 1 && animation.intensityBins <= 65536, reader.child("intensity"),
          "must be in [1, 65536]");
  animation.gradientBins = reader.integer("gradient", animation.gradientBins);
  require(animation.gradientBins >= 1 && animation.gradientBins <= 65536, reader.child("gradient"),
          "must be in [1, 65536]");
  reader.finish();
}

void parseRepresentations(ObjectReader reader, AnimationSettings& animation) {
  for (const auto& entry : enumTable<Representation>()) {
    if (entry.value == Representation::kVolume || !reader.has(std::string(entry.name))) continue;
    ObjectReader representation(reader.raw(std::string(entry.name)), reader.child(std::string(entry.name)));
    RepresentationPlacement& placement = animation.placements[std::size_t(entry.value)];
    if (representation.has("placement")) {
      const json& value = representation.raw("placement");
      const std::string path = representation.child("placement");
      if (value.is_string()) {
        if (value.get<std::string>() != "right")
          fail(path, ": \"", value.get<std::string>(), "\" is not \"right\" or {\"matrix\": [16 numbers]}");
        placement.matrix.reset();
      } else {
        ObjectReader matrix(value, path);
        if (!matrix.has("matrix")) fail(matrix.child("matrix"), ": missing");
        const json& m = matrix.raw("matrix");
        if (!m.is_array() || m.size() != 16)
          fail(matrix.child("matrix"), ": expected 16 numbers (4 rows of 4), got ", describe(m));
        glm::dmat4 result(1.0);
        for (int row = 0; row < 4; ++row) {
          for (int column = 0; column < 4; ++column) {
            result[column][row] =
                ObjectReader::numberValue(m[std::size_t(4 * row + column)],
                                          matrix.child("matrix") + "[" + std::to_string(4 * row + column) + "]");
          }
        }
        require(result[0][3] == 0.0 && result[1][3] == 0.0 && result[2][3] == 0.0 && result[3][3] == 1.0,
                matrix.child("matrix"), "the last row must be [0, 0, 0, 1] (an affine placement)");
        require(std::abs(glm::determinant(glm::dmat3(result))) > 0.0, matrix.child("matrix"), "must be invertible");
        matrix.finish();
        placement.matrix = result;
      }
    }
    representation.finish();
  }
  reader.finish();
}

// A weight point: [x, y] in the polygon's plane, or a representation's name for its vertex.
glm::dvec2 weightPoint(const json& value, const std::string& path, const WeightStates& states) {
  if (!value.is_string()) return ObjectReader::vectorValue<2>(value, path);
  const std::string name = value.get<std::string>();
  for (std::size_t i = 0; i < states.representations.size(); ++i)
    if (nameOf(states.representations[i]) == name) return states.polygon[i];
  fail(path, ": \"", name, "\" is not one of animation.endpoints.representations");
}

void parseEndpoints(ObjectReader reader, WeightStates& states) {
  if (!reader.has("representations")) fail(reader.child("representations"), ": missing");
  const json& names = reader.raw("representations");
  const std::string namesPath = reader.child("representations");
  if (!names.is_array() || names.size() < 3)
    fail(namesPath, ": expected 3 or 4 representation names (two endpoints are animation.from and .to), got ",
         describe(names));
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string path = namesPath + "[" + std::to_string(i) + "]";
    if (!names[i].is_string()) fail(path, ": expected a representation name, got ", describe(names[i]));
    const auto representation = valueNamed<Representation>(names[i].get<std::string>());
    if (!representation) fail(path, ": \"", names[i].get<std::string>(), "\" is not a representation");
    for (const Representation before : states.representations)
      if (before == *representation) fail(path, ": \"", names[i].get<std::string>(), "\" is named twice");
    states.representations.push_back(*representation);
  }
  const std::size_t n = states.representations.size();
  if (reader.has("polygon")) {
    const json& polygon = reader.raw("polygon");
    if (!polygon.is_array() || polygon.size() != n)
      fail(reader.child("polygon"), ": expected ", n, " points [x, y], one per representation, got ",
           describe(polygon));
    for (std::size_t i = 0; i < n; ++i)
      states.polygon.push_back(
          ObjectReader::vectorValue<2>(polygon[i], reader.child("polygon") + "[" + std::to_string(i) + "]"));
  } else {
    // A regular polygon on the unit circle, the first vertex at the top.
    for (std::size_t i = 0; i < n; ++i) {
      const double angle = 2.0 * std::acos(-1.0) * (0.25 + double(i) / double(n));
      states.polygon.push_back({std::cos(angle), std::sin(angle)});
    }
  }
  for (const char* key : {"from", "to"}) {
    if (!reader.has(key)) fail(reader.child(key), ": missing (a weight point [x, y] or a representation's name)");
    (std::string(key) == "from" ? states.from : states.to) = weightPoint(reader.raw(key), reader.child(key), states);
  }
  reader.finish();
}

// true (the default tint), false, or {"color": [r, g, b], "strength": s}.
void parseHighlight(ObjectReader& reader, TrajectorySettings& trajectories) {
  const json& value = reader.raw("highlight");
  const std::string path = reader.child("highlight");
  if (value.is_boolean()) {
    trajectories.highlight = value.get<bool>() ? std::optional(NeighbourhoodHighlight{}) : std::nullopt;
    return;
  }
  ObjectReader highlight(value, path);
  NeighbourhoodHighlight h;
  h.color = highlight.vector<3>("color", h.color);
  require(glm::all(glm::greaterThanEqual(h.color, glm::dvec3(0.0))) &&
              glm::all(glm::lessThanEqual(h.color, glm::dvec3(1.0))),
          highlight.child("color"), "must lie in [0, 1]");
  h.strength = highlight.number("strength", h.strength);
  require(h.strength >= 0.0 && h.strength <= 1.0, highlight.child("strength"), "must be in [0, 1]");
  highlight.finish();
  trajectories.highlight = h;
}

void parseTrajectories(ObjectReader reader, TrajectorySettings& trajectories) {
  if (!reader.has("select"))
    fail("trajectories.select: missing (the neighbourhood: a sphere, box, window or histogram region)");
  parseSelection(ObjectReader(reader.raw("select"), "trajectories.select"), trajectories.select, true);
  trajectories.maxLines = reader.integer("max_lines", trajectories.maxLines);
  require(trajectories.maxLines >= 1 && trajectories.maxLines <= 65536, reader.child("max_lines"),
          "must be in [1, 65536]");
  trajectories.segments = reader.integer("segments", trajectories.segments);
  require(trajectories.segments >= 1 && trajectories.segments <= 1024, reader.child("segments"),
          "must be in [1, 1024]");
  if (reader.has("highlight")) parseHighlight(reader, trajectories);
  reader.finish();
}

json histogramRegionJson(const HistogramRegion& region) {
  if (const auto* r = std::get_if<HistogramRectangle>(&region))
    return {{"rectangle", {{"min", {r->min.x, r->min.y}}, {"max", {r->max.x, r->max.y}}}}};
  const HistogramDisc& d = std::get<HistogramDisc>(region);
  return {{"disc", {{"centre", {d.centre.x, d.centre.y}}, {"radius", d.radius}}}};
}

}  // namespace

void parseAnimation(ObjectReader& root, Scene& scene) {
  if (root.has("trajectories") && !root.has("animation"))
    fail("trajectories: the curves of a transition; the scene has no animation");
  if (!root.has("animation")) return;
  ObjectReader reader(root.raw("animation"), "animation");
  AnimationSettings animation;
  if (reader.has("endpoints")) {
    if (reader.has("from") || reader.has("to"))
      fail("animation.endpoints: the weight states give the transition's ends; animation.from and .to do not apply");
    WeightStates states;
    parseEndpoints(ObjectReader(reader.raw("endpoints"), "animation.endpoints"), states);
    animation.endpoints = std::move(states);
  }
  animation.from = reader.choice("from", animation.from);
  animation.to = reader.choice("to", animation.to);
  if (animation.from == animation.to)
    fail("animation.to: \"", nameOf(animation.to), "\" is also animation.from; a transition needs two representations");
  if (animation.from != Representation::kVolume && animation.to != Representation::kVolume)
    fail("animation.from: transitions run between the volume and a histogram; \"", nameOf(animation.from), "\" to \"",
         nameOf(animation.to), "\" has no volume");
  const double t = reader.number("t", 0.0);
  require(t >= 0.0 && t <= 1.0, "animation.t", "must be in [0, 1]");
  animation.k = uint32_t(std::llround(t * double(kTransitionSteps)));  // D11: t = k / 2^24
  animation.degree = reader.integer("degree", animation.degree);
  require(animation.degree >= 1 && animation.degree <= 3, "animation.degree", "must be 1, 2 or 3");
  animation.lift = reader.number("lift", animation.lift);
  animation.outward = reader.number("outward", animation.outward);
  if (reader.has("delay")) parseDelay(ObjectReader(reader.raw("delay"), "animation.delay"), animation.delay);
  if (reader.has("ptf")) parsePtf(reader, animation);
  animation.ptfUniformShare = reader.number("ptf_uniform_share", animation.ptfUniformShare);
  require(animation.ptfUniformShare >= 0.0 && animation.ptfUniformShare <= 1.0, "animation.ptf_uniform_share",
          "must be in [0, 1]");
  animation.easing = reader.choice("easing", animation.easing);
  animation.split = reader.choice("split", animation.split);
  animation.frozen = reader.boolean("frozen", animation.frozen);
  if (reader.has("select"))
    parseSelection(ObjectReader(reader.raw("select"), "animation.select"), animation.select, false);
  if (reader.has("bins")) parseBins(ObjectReader(reader.raw("bins"), "animation.bins"), animation);
  animation.histogramScale = reader.choice("histogram_scale", animation.histogramScale);
  if (reader.has("representations"))
    parseRepresentations(ObjectReader(reader.raw("representations"), "animation.representations"), animation);
  reader.finish();
  if (root.has("trajectories")) {
    TrajectorySettings trajectories;
    parseTrajectories(ObjectReader(root.raw("trajectories"), "trajectories"), trajectories);
    animation.trajectories = trajectories;
  }
  // §2.6: the raycaster leaves moved voxels out by thresholds on post-classified composite samples.
  if (scene.mode != BlendMode::kComposite || scene.classification != Classification::kPost)
    fail("animation: transitions render with mode \"composite\" and classification \"post\" (the scene has \"",
         nameOf(scene.mode), "\" and \"", nameOf(scene.classification), "\")");
  scene.animation = animation;
}

void writeAnimation(const Scene& scene, nlohmann::json& out) {
  if (!scene.animation) return;
  const AnimationSettings& a = *scene.animation;
  auto vec = [](auto v) {
    json array = json::array();
    for (int i = 0; i < v.length(); ++i) array.push_back(v[i]);
    return array;
  };
  json delay = {
      {"attribute", nameOf(a.delay.attribute)}, {"order", nameOf(a.delay.order)}, {"min_steps", a.delay.minSteps}};
  delay["value"] = a.delay.value ? json(*a.delay.value) : json("optimal");
  json animation = {{"t", a.t()},
                    {"degree", a.degree},
                    {"lift", a.lift},
                    {"outward", a.outward},
                    {"delay", delay},
                    {"ptf_uniform_share", a.ptfUniformShare},
                    {"easing", nameOf(a.easing)},
                    {"split", nameOf(a.split)},
                    {"frozen", a.frozen},
                    {"bins", {{"intensity", a.intensityBins}, {"gradient", a.gradientBins}}},
                    {"histogram_scale", nameOf(a.histogramScale)}};
  if (a.endpoints) {
    json names = json::array(), polygon = json::array();
    for (const Representation r : a.endpoints->representations) names.push_back(nameOf(r));
    for (const glm::dvec2& p : a.endpoints->polygon) polygon.push_back(vec(p));
    animation["endpoints"] = {{"representations", names},
                              {"polygon", polygon},
                              {"from", vec(a.endpoints->from)},
                              {"to", vec(a.endpoints->to)}};
  } else {
    animation["from"] = nameOf(a.from);
    animation["to"] = nameOf(a.to);
  }
  if (a.ptf == PtfKind::kPoints) {
    json points = json::array();
    for (const glm::dvec2& p : a.ptfPoints) points.push_back(vec(p));
    animation["ptf"] = {{"points", points}};
  } else {
    animation["ptf"] = nameOf(a.ptf);
  }
  json select = json::object();
  if (a.select.window) select["window"] = vec(*a.select.window);
  if (a.select.sphere)
    select["sphere"] = {{"centre", vec(a.select.sphere->centre)}, {"diameter", a.select.sphere->diameter}};
  if (a.select.box) select["box"] = {{"min", vec(a.select.box->min)}, {"max", vec(a.select.box->max)}};
  if (!select.empty()) animation["select"] = select;
  json representations = json::object();
  for (const auto& entry : enumTable<Representation>()) {
    const auto& matrix = a.placements[std::size_t(entry.value)].matrix;
    if (!matrix) continue;
    json m = json::array();
    for (int row = 0; row < 4; ++row)
      for (int column = 0; column < 4; ++column) m.push_back((*matrix)[column][row]);
    representations[std::string(entry.name)] = {{"placement", {{"matrix", m}}}};
  }
  if (!representations.empty()) animation["representations"] = representations;
  out["animation"] = animation;
  if (a.trajectories) {
    const TrajectorySettings& t = *a.trajectories;
    json neighbourhood = json::object();
    if (t.select.window) neighbourhood["window"] = vec(*t.select.window);
    if (t.select.sphere)
      neighbourhood["sphere"] = {{"centre", vec(t.select.sphere->centre)}, {"diameter", t.select.sphere->diameter}};
    if (t.select.box) neighbourhood["box"] = {{"min", vec(t.select.box->min)}, {"max", vec(t.select.box->max)}};
    if (t.select.histogram) neighbourhood["histogram"] = histogramRegionJson(*t.select.histogram);
    out["trajectories"] = {{"select", neighbourhood}, {"max_lines", t.maxLines}, {"segments", t.segments}};
    if (t.highlight) {
      out["trajectories"]["highlight"] = {{"color", vec(t.highlight->color)}, {"strength", t.highlight->strength}};
    }
  }
}

}  // namespace voltra
