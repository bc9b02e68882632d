// A validated scene: what to render and how. Built from JSON by scene_json.hpp; every
// field here has a key in docs/scene.md. Defaults that depend on the data
// (window, camera framing) are resolved by resolveDefaults() once the volume is loaded.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/animation_settings.hpp"
#include "scene/scene_enums.hpp"
#include "volume/empty_space.hpp"
#include "volume/transfer_function.hpp"
#include "volume/transfer_ramps.hpp"
#include "volume/voxel_type.hpp"

namespace voltra {

class Volume;

struct VolumeSource {
  // Either a file in any format engine/io reads (docs/io.md) ...
  std::filesystem::path file;
  // Headerless raw files: dims and type (the type as stored: "int8", "float64", ...),
  // from the scene or a sidecar; both are required together. Other formats have a header.
  glm::ivec3 dims{0};                    // also the size of a generated volume
  VoxelType type = VoxelType::kFloat32;  // in memory (raw: what rawType converts to)
  std::string rawType;                   // raw: the stored type; empty: not raw or from the sidecar
  std::optional<bool> bigEndian;         // raw: "endianness"; default little
  std::optional<uint64_t> headerBytes;   // raw: "header_bytes" to skip before the voxels
  std::optional<int> component;          // multi-component and multi-frame files: which one
  std::string modality;                  // "CT" selects the CT window; empty: from the header
  // World axes are the patient's LPS axes (+x left, +y posterior, +z superior), as medical
  // headers say: the default view is then from the front, head up. Unset: from the header.
  std::optional<bool> patientFrame;
  // ... or a generated volume.
  std::string generator;
  double value = 1.0;
  // Geometry: overrides what the file says; generated volumes default to 1 and 0.
  std::optional<glm::dvec3> spacing;
  std::optional<glm::dvec3> origin;     // corner of voxel 0
  std::optional<glm::dmat3> direction;  // columns: world directions of the index axes
  bool isGenerated() const { return !generator.empty(); }
  bool isRaw() const { return !rawType.empty(); }
};

struct CameraSettings {
  Projection projection = Projection::kPerspective;
  std::optional<glm::dvec3> eye;     // default: framed from +z (patient frame: from the front)
  std::optional<glm::dvec3> target;  // default: the volume's centre
  std::optional<glm::dvec3> up;      // default: +y (patient frame: superior, +z), see resolveDefaults
  double fovDeg = 30.0;
  std::optional<double> orthoHeight;  // default: the bounding sphere's diameter
};

struct LightSettings {
  LightType type = LightType::kHeadlight;
  glm::dvec3 direction{0.0, 0.0, 1.0};  // towards the light, world space (directional light)
};

struct ShadingSettings {
  bool enabled = false;
  double ka = 0.2, kd = 0.7, ks = 0.3, shininess = 10.0;
};

// The keys among these that the scene set itself (a file, --set or the report's settings):
// resolveDefaults fills the others from the data (docs/scene.md, "Defaults from the data").
struct GivenKeys {
  bool transferFunction = false;
  bool shading = false;
  bool iso = false;
  bool interpolation = false;
  bool lutSize = false;
};

struct ImageSettings {
  int width = 512;
  int height = 512;
  glm::dvec4 background{0.0, 0.0, 0.0, 1.0};
};

// Table resolutions a scene may ask for (lut_size, preintegration_size).
inline constexpr int kMaxLutSize = 16384;
inline constexpr int kMinPreintegrationSize = 16;
inline constexpr int kMaxPreintegrationSize = 1024;
// The threshold `true` names, and "auto"'s until an output chooses (scene/output_precision.hpp).
inline constexpr double kDefaultEarlyTermination = 0.99;

// hybrid: voxels whose coordinate along `axis` is below `index` are splats, the others raycast.
struct HybridSplit {
  Axis axis = Axis::kX;
  int index = 0;
};

struct SplatSettings {
  SplatKernel kernel = SplatKernel::kGaussian;
  SplatBlend blend = SplatBlend::kUnsorted;
  // Point size = size x kernel's factor (2.5 Gaussian, 1 flat) x the projected voxel unit.
  double size = 1.0;
  // A transition's arrived splats kept in an image between frames of one camera, and only
  // the newly arrived drawn over it (render/arrived_splats.hpp); costs the layer's size again.
  bool reuseArrived = true;
  // A transition's splats at rest in the 2D histogram, of one bin and value, drawn as one
  // point each (plan/splat_stacks.hpp), in place of the reuse above where it applies.
  bool stacks = true;
  // At most this many splats drawn per frame: of a longer splat list, a stable hashed subset
  // of budget / N of them, each standing for N / budget voxels (plan/splat_subset.hpp).
  std::optional<int> budget;
};

// A polyline in world coordinates; its colour (straight RGBA) or the lines' default.
struct Polyline {
  std::vector<glm::dvec3> points;
  std::optional<glm::dvec4> color;
};

// Illuminated lines (Zoeckler et al., with the corrected specular term: docs/rendering.md).
struct LineSettings {
  std::vector<Polyline> polylines;  // empty: no lines
  // The file the polylines come from (io::loadSceneLines reads it into `polylines`).
  std::optional<std::filesystem::path> file;
  glm::dvec4 color{1.0, 1.0, 1.0, 1.0};
  // Colour each vertex by the transfer function at the volume's value there (alpha: opacity).
  bool colorByValue = false;
  double opacity = 1.0;  // multiplies every line's alpha
  double width = 1.0;    // pixels
  LineMode rasterization = LineMode::kDefault;
  bool lit = true;               // false: flat colour
  double diffuseExponent = 1.0;  // (L.N)^p, Stalling et al.
  std::size_t segmentCount() const {
    std::size_t segments = 0;
    for (const Polyline& line : polylines) segments += line.points.size() > 1 ? line.points.size() - 1 : 0;
    return segments;
  }
};

struct Scene {
  VolumeSource volume;
  // Raw values: the scene's, else from the data (resolveDefaults).
  std::optional<glm::dvec2> window;
  // The window of a preset the scene names (Hounsfield units): taken for CT data in HU
  // where the scene sets no window.
  std::optional<glm::dvec2> presetWindow;
  // `labels`: show the volume as a label map; nullopt is "auto" (detected from the data).
  std::optional<bool> labels;
  BlendMode mode = BlendMode::kComposite;
  double iso = 0.5;   // windowed value
  double step = 0.5;  // voxel units
  Interpolation interpolation = Interpolation::kTrilinear;
  bool jitter = false;
  uint32_t jitterSeed = 0;
  std::optional<double> earlyTermination = kDefaultEarlyTermination;  // nullopt: off
  // No scene key chose the threshold ("auto"): the output's policy may choose another
  // (scene/output_precision.hpp); until it does, the threshold above holds.
  bool earlyTerminationAuto = true;
  TransferFunction transferFunction = TransferFunction::ramp();
  CameraSettings camera;
  LightSettings light;
  ShadingSettings shading;
  ImageSettings image;
  Classification classification = Classification::kPost;
  GradientMethod gradient = GradientMethod::kStored;
  double gradientOpacity = 0.0;  // 0: off; else opacity scale per windowed gradient unit
  std::optional<int> brickSize;  // empty: "auto", chosen per scene (volume/brick_size.hpp)
  bool emptySpaceSkipping = true;
  glm::ivec2 tile{8, 8};
  int lutSize = 4096;
  TransferEvaluation transferEvaluation = TransferEvaluation::kAuto;
  ValueAtlas valueAtlas = ValueAtlas::kAuto;  // the renderer's scene() holds the choice made
  AtlasSlots atlasSlots = AtlasSlots::kAuto;  // the same
  int preintegrationSize = 256;               // entries per axis of the pre-integration table
  RenderMode renderMode = RenderMode::kRaycast;
  HybridSplit hybrid;
  SplatSettings splats;
  LineSettings lines;
  GeometryCompositing compositing = GeometryCompositing::kInRay;
  std::optional<AnimationSettings> animation;  // a transition (docs/transitions.md); none: static

  bool hasSplats() const { return renderMode == RenderMode::kSplats || renderMode == RenderMode::kHybrid; }
  bool hasRaycast() const { return renderMode == RenderMode::kRaycast || renderMode == RenderMode::kHybrid; }
  // The histogram a histogram render mode draws as a chart (no renderer); nullopt otherwise.
  std::optional<Representation> histogramImage() const;
  bool hasLines() const { return lines.segmentCount() > 0; }
  // The tint of the trajectories' neighbourhood (trajectories.highlight), or null.
  const NeighbourhoodHighlight* neighbourhoodHighlight() const {
    return animation && animation->trajectories && animation->trajectories->highlight
               ? &*animation->trajectories->highlight
               : nullptr;
  }
  // Splats or lines: a geometry layer that the raycast meets (GeometryCompositing).
  bool hasGeometry() const { return hasSplats() || hasLines(); }

  GivenKeys given;
};

// The opacity exponent the transfer function table is baked with: composite integrates
// step opacities (one step = `step` voxels), the other modes read per-voxel opacity.
inline double lutStepRatio(const Scene& scene) { return scene.mode == BlendMode::kComposite ? scene.step : 1.0; }

// The transfer function as ramps when composite post-classified samples evaluate it exactly
// (volume/transfer_ramps.hpp: a power-of-two step, at most 8 pieces per channel group);
// nullopt when they read the table. Throws for "exact" where that is not possible.
std::optional<TransferRamps> exactTransfer(const Scene& scene);

// What the defaults took the data for: "label map, 3 labels", "CT in Hounsfield units",
// "constant (0)", ... (`voltra info` prints it), and the label maps' label count.
struct DataDescription {
  std::string text;
  std::size_t labels = 0;  // values other than 0, for a label map
};

// Fills the defaults that depend on the volume (data_defaults.hpp, and the camera: target,
// eye, up, ortho height), logging the warnings they raise (a constant volume).
DataDescription resolveDefaults(Scene& scene, const Volume& volume);

// What empty-space skipping leaves out in each mode.
SkipRule skipRuleFor(BlendMode mode);

}  // namespace voltra
