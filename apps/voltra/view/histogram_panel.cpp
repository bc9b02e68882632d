// The 2D histogram panel: intensity x gradient magnitude of the animated voxels (log counts,
// one rectangle per bin on the draw list), axes labelled in raw units. On scenes with
// `animation`, a drag sets trajectories.select.histogram (a rectangle; with shift a disc
// about the press), and the bins the neighbourhood's voxels fall in are highlighted
// however it is selected (brushing). A slider sets the sphere a ctrl-click on the volume
// picks. The histogram is recomputed when what it depends on changes and no widget is held.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "core/error.hpp"
#include "view/histogram_view.hpp"
#include "view/neighbourhood_edits.hpp"
#include "view/panel.hpp"

namespace voltra::view {
namespace {

// Display bins: fine enough to select by, few enough rectangles for the draw list.
constexpr int kColumns = 64, kRows = 64;
constexpr float kSide = 256.0f;   // the plot, pixels
constexpr float kMargin = 40.0f;  // left of the plot, for the gradient axis' labels

// What the histogram's voxels depend on: the transfer function, the window, animation.select.
struct AttributeKey {
  std::vector<ControlPoint> points;
  std::optional<glm::dvec2> window;
  int lutSize = 0;
  VoxelSelection select;
  bool operator==(const AttributeKey& other) const {
    if (points.size() != other.points.size()) return false;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (points[i].value != other.points[i].value || points[i].rgba != other.points[i].rgba) return false;
    }
    return window == other.window && lutSize == other.lutSize && select == other.select;
  }
};

AttributeKey keyOf(const Scene& scene) {
  return {scene.transferFunction.points(), scene.window, scene.lutSize,
          scene.animation ? scene.animation->select : VoxelSelection{}};
}

std::optional<VoxelSelection> neighbourhoodOf(const Scene& scene) {
  if (!scene.animation || !scene.animation->trajectories) return std::nullopt;
  return scene.animation->trajectories->select;
}

class HistogramPanel final : public Panel {
 public:
  explicit HistogramPanel(const Volume& volume) : volume_(volume) {}

  void draw(PanelContext& c) override {
    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(viewport->Pos.x + 10, viewport->Pos.y + viewport->Size.y - 10),
                            ImGuiCond_FirstUseEver, ImVec2(0.0f, 1.0f));
    ImGui::SetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("2D histogram", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
      ImGui::End();
      return;
    }
    refresh(c.settings);
    if (!error_.empty()) {
      ImGui::TextWrapped("%s", error_.c_str());
    } else {
      plot(c);
    }
    if (c.settings.animation) {
      float diameter = float(c.pickDiameter);
      if (ImGui::SliderFloat("pick diameter", &diameter, float(volume_.voxelUnit()), float(diagonal()), "%.2f"))
        c.pickDiameter = diameter;
      ImGui::TextDisabled("drag: rectangle | shift-drag: disc | ctrl-click the volume: sphere");
      ImGui::Text("neighbourhood: %llu voxels", static_cast<unsigned long long>(view_.neighbourhood));
      if (c.settings.animation->trajectories) {
        bool highlight = bool(c.settings.animation->trajectories->highlight);
        if (ImGui::Checkbox("highlight it in the volume and the splats", &highlight)) {
          setHighlight(c.settings, highlight);
          c.edited = true;
        }
      }
    } else {
      ImGui::TextDisabled("a scene with animation selects trajectories here");
    }
    ImGui::End();
  }

 private:
  double diagonal() const { return glm::length(volume_.indexToWorld() * glm::dvec3(volume_.dims())); }

  void refresh(const Scene& scene) {
    const AttributeKey key = keyOf(scene);
    const bool voxelsChanged = !key_ || !(*key_ == key);
    if (voxelsChanged && key_ && ImGui::IsAnyItemActive()) return;  // recomputed once the drag ends
    const std::optional<VoxelSelection> neighbourhood = neighbourhoodOf(scene);
    if (!voxelsChanged && neighbourhood == neighbourhood_) return;
    try {
      if (voxelsChanged) attributes_ = viewedAttributes(scene, volume_);
      view_ = histogramView(scene, volume_, attributes_, kColumns, kRows);
      error_.clear();
    } catch (const Error& error) {
      error_ = error.what();
    }
    key_ = key;
    neighbourhood_ = neighbourhood;
  }

  void plot(PanelContext& c) {
    const ImVec2 cursor = ImGui::GetCursorScreenPos();
    const ImVec2 origin(cursor.x + kMargin, cursor.y);
    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw->AddRectFilled(origin, ImVec2(origin.x + kSide, origin.y + kSide), IM_COL32(20, 20, 26, 255));
    const float w = kSide / float(view_.columns), h = kSide / float(view_.rows);
    const double top = std::log1p(double(view_.maxCount));
    uint64_t neighbourMax = 0;
    for (const uint64_t n : view_.neighbours) neighbourMax = std::max(neighbourMax, n);
    for (int row = 0; row < view_.rows; ++row) {
      for (int column = 0; column < view_.columns; ++column) {
        const std::size_t bin = std::size_t(column) + std::size_t(view_.columns) * std::size_t(row);
        if (view_.counts[bin] == 0) continue;
        const float shade = float(0.15 + 0.85 * std::log1p(double(view_.counts[bin])) / top);
        const ImVec2 lo(origin.x + float(column) * w, origin.y + kSide - float(row + 1) * h);
        const ImVec2 hi(lo.x + w, lo.y + h);
        const uint64_t n = view_.neighbours[bin];
        const ImU32 colour = n > 0 ? ImGui::ColorConvertFloat4ToU32(ImVec4(1.0f, 0.35f + 0.5f * shade, 0.1f, 1.0f))
                                   : ImGui::ColorConvertFloat4ToU32(ImVec4(0.8f * shade, 0.85f * shade, shade, 1.0f));
        draw->AddRectFilled(lo, hi, colour);
      }
    }
    axes(draw, origin);
    const auto toScreen = [&](glm::dvec2 p) {
      return ImVec2(origin.x + float(p.x) * kSide, origin.y + (1.0f - float(p.y)) * kSide);
    };
    const auto outline = [&](const HistogramRegion& region, ImU32 colour) {
      if (const auto* r = std::get_if<HistogramRectangle>(&region)) {
        const ImVec2 a = toScreen({r->min.x, r->max.y}), b = toScreen({r->max.x, r->min.y});
        draw->AddRect(a, b, colour, 0.0f, ImDrawFlags_None, 1.5f);
      } else {
        const HistogramDisc& d = std::get<HistogramDisc>(region);
        draw->AddCircle(toScreen(d.centre), float(d.radius) * kSide, colour, 48, 1.5f);
      }
    };
    if (neighbourhood_ && neighbourhood_->histogram) outline(*neighbourhood_->histogram, IM_COL32(255, 200, 60, 255));

    ImGui::SetCursorScreenPos(origin);
    ImGui::InvisibleButton("2D histogram plot", ImVec2(kSide, kSide));
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    const glm::dvec2 at(std::clamp(double(mouse.x - origin.x) / kSide, 0.0, 1.0),
                        std::clamp(1.0 - double(mouse.y - origin.y) / kSide, 0.0, 1.0));
    if (ImGui::IsItemActivated()) {
      from_ = at;
      disc_ = ImGui::GetIO().KeyShift;
    }
    if (ImGui::IsItemActive()) outline(draggedRegion(from_, at, disc_), IM_COL32(255, 255, 255, 200));
    // A click without a drag (under half a display bin) selects nothing.
    if (ImGui::IsItemDeactivated() && c.settings.animation && glm::length(at - from_) >= 0.5 / kColumns) {
      try {
        selectHistogramRegion(c.settings, draggedRegion(from_, at, disc_));
        c.edited = true;
        refusal_.clear();
      } catch (const Error& error) {
        refusal_ = error.what();
      }
    }
    ImGui::SetCursorScreenPos(ImVec2(cursor.x, origin.y + kSide + 2.0f * ImGui::GetTextLineHeight() + 4.0f));
    if (!refusal_.empty()) ImGui::TextWrapped("%s", refusal_.c_str());
  }

  void axes(ImDrawList* draw, ImVec2 origin) const {
    const ImU32 text = IM_COL32(220, 220, 220, 255);
    char label[64];
    std::snprintf(label, sizeof label, "%.4g", view_.intensityRange.x);
    draw->AddText(ImVec2(origin.x, origin.y + kSide + 2.0f), text, label);
    std::snprintf(label, sizeof label, "%.4g", view_.intensityRange.y);
    draw->AddText(ImVec2(origin.x + kSide - ImGui::CalcTextSize(label).x, origin.y + kSide + 2.0f), text, label);
    const char* intensity = "intensity";
    draw->AddText(ImVec2(origin.x + 0.5f * (kSide - ImGui::CalcTextSize(intensity).x),
                         origin.y + kSide + 2.0f + ImGui::GetTextLineHeight()),
                  text, intensity);
    std::snprintf(label, sizeof label, "%.3g", view_.gradientMax);
    draw->AddText(ImVec2(origin.x - kMargin, origin.y), text, label);
    draw->AddText(ImVec2(origin.x - kMargin, origin.y + kSide - ImGui::GetTextLineHeight()), text, "0");
    draw->AddText(ImVec2(origin.x - kMargin, origin.y + 0.5f * kSide - ImGui::GetTextLineHeight()), text, "|grad|");
  }

  const Volume& volume_;
  std::optional<AttributeKey> key_;
  std::optional<VoxelSelection> neighbourhood_;
  anim::VoxelAttributes attributes_;
  HistogramView view_;
  std::string error_;
  std::string refusal_;
  glm::dvec2 from_{0.0};
  bool disc_ = false;
};

}  // namespace

std::unique_ptr<Panel> makeHistogramPanel(const Volume& volume) { return std::make_unique<HistogramPanel>(volume); }

}  // namespace voltra::view
