// The transfer-function editor: the opacity curve and colours of the control points drawn
// over the histogram of the windowed values (log counts); double-click adds a point, drag
// moves one, right-click deletes one; the selected point's colour and numbers; the presets
// of assets/presets; and the window as two handles over the whole range's histogram.
#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "core/error.hpp"
#include "scene/presets.hpp"
#include "view/panel.hpp"
#include "view/transfer_edits.hpp"

namespace voltra::view {
namespace {

constexpr float kPointRadius = 5.0f;

ImU32 colourOf(glm::dvec4 rgba, double alpha = 1.0) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(float(rgba.r), float(rgba.g), float(rgba.b), float(alpha)));
}

// Histogram bars, heights by log(1 + count) against the largest.
void drawBars(ImDrawList* draw, ImVec2 origin, ImVec2 size, const std::vector<double>& counts) {
  double top = 0.0;
  for (double count : counts) top = std::max(top, count);
  if (top <= 0.0) return;
  const float width = size.x / float(counts.size());
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const float h = float(std::log1p(counts[i]) / std::log1p(top)) * size.y;
    const float x = origin.x + float(i) * width;
    draw->AddRectFilled(ImVec2(x, origin.y + size.y - h), ImVec2(x + width, origin.y + size.y),
                        IM_COL32(90, 90, 110, 255));
  }
}

class TransferPanel final : public Panel {
 public:
  void draw(PanelContext& c) override {
    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(viewport->Pos.x + viewport->Size.x - 10, viewport->Pos.y + 10),
                            ImGuiCond_FirstUseEver, ImVec2(1.0f, 0.0f));
    if (!ImGui::Begin("Transfer function", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
      ImGui::End();
      return;
    }
    presets(c);
    windowStrip(c);
    curve(c);
    selectedPoint(c);
    ImGui::TextDisabled("double-click: add | drag: move | right-click: delete");
    ImGui::End();
  }

 private:
  void presets(PanelContext& c) {
    if (!ImGui::BeginCombo("preset", "choose...")) return;
    for (const TransferPreset& preset : transferPresets()) {
      if (ImGui::Selectable(preset.name.c_str())) {
        c.settings.transferFunction = preset.function;
        selected_ = -1;
        c.edited = true;
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", preset.description.c_str());
    }
    ImGui::EndCombo();
  }

  void windowStrip(PanelContext& c) {
    if (!c.settings.window) return;
    glm::dvec2& window = *c.settings.window;
    const ImVec2 size(kWidth * c.uiScale, 40.0f * c.uiScale);
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw->AddRectFilled(origin, ImVec2(origin.x + size.x, origin.y + size.y), IM_COL32(30, 30, 36, 255));
    const ValueBins& bins = c.bins;
    drawBars(draw, origin, size, windowedCounts(bins, {bins.lo, bins.hi}, int(size.x / 2)));
    const double span = bins.hi - bins.lo;
    auto xOf = [&](double v) { return origin.x + float((v - bins.lo) / span) * size.x; };
    for (int h = 0; h < 2; ++h) {
      const float x = xOf(window[h]);
      draw->AddLine(ImVec2(x, origin.y), ImVec2(x, origin.y + size.y), IM_COL32(255, 200, 60, 255), 2.0f);
    }
    ImGui::InvisibleButton("window handles", size);
    const double mouse = bins.lo + double(ImGui::GetIO().MousePos.x - origin.x) / size.x * span;
    if (ImGui::IsItemActivated()) handle_ = std::abs(mouse - window.x) < std::abs(mouse - window.y) ? 0 : 1;
    if (ImGui::IsItemActive() && handle_ >= 0 && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
      setWindowEnd(window, handle_, mouse, span);
      c.edited = true;
    }
    if (!ImGui::IsItemActive()) handle_ = -1;
    float ends[2] = {float(window.x), float(window.y)};
    if (ImGui::DragFloat2("window", ends, float(span / 500.0))) {
      setWindowEnd(window, 0, ends[0], span);
      setWindowEnd(window, 1, ends[1], span);
      c.edited = true;
    }
  }

  // One end of the window moved, kept a thousandth of the range from the other.
  static void setWindowEnd(glm::dvec2& window, int end, double value, double span) {
    const double gap = span * 1e-3;
    if (end == 0) window.x = std::min(value, window.y - gap);
    if (end == 1) window.y = std::max(value, window.x + gap);
  }

  void curve(PanelContext& c) {
    TransferFunction& function = c.settings.transferFunction;
    const ImVec2 size(kWidth * c.uiScale, 150.0f * c.uiScale);
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw->AddRectFilled(origin, ImVec2(origin.x + size.x, origin.y + size.y), IM_COL32(30, 30, 36, 255));
    if (c.settings.window) drawBars(draw, origin, size, windowedCounts(c.bins, *c.settings.window, int(size.x / 2)));
    auto pointAt = [&](const ControlPoint& p) {
      return ImVec2(origin.x + float(p.value) * size.x, origin.y + (1.0f - float(p.rgba.a)) * size.y);
    };
    const auto& points = function.points();
    std::vector<ImVec2> line;
    line.push_back(ImVec2(origin.x, pointAt(points.front()).y));
    for (const ControlPoint& p : points) line.push_back(pointAt(p));
    line.push_back(ImVec2(origin.x + size.x, pointAt(points.back()).y));
    draw->AddPolyline(line.data(), int(line.size()), IM_COL32(230, 230, 230, 255), ImDrawFlags_None, 1.5f);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const ImVec2 at = pointAt(points[i]);
      draw->AddCircleFilled(at, kPointRadius * c.uiScale, colourOf(points[i].rgba));
      draw->AddCircle(at, kPointRadius * c.uiScale + 1.0f,
                      int(i) == selected_ ? IM_COL32(255, 200, 60, 255) : IM_COL32(255, 255, 255, 160));
    }
    ImGui::InvisibleButton("transfer curve", size,
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    const double value = std::clamp(double(mouse.x - origin.x) / size.x, 0.0, 1.0);
    const double alpha = std::clamp(1.0 - double(mouse.y - origin.y) / size.y, 0.0, 1.0);
    int hovered = -1;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const ImVec2 at = pointAt(points[i]);
      if (std::hypot(at.x - mouse.x, at.y - mouse.y) <= kPointRadius * c.uiScale + 3.0f) hovered = int(i);
    }
    try {
      if (ImGui::IsItemActivated() && hovered >= 0) dragging_ = selected_ = hovered;
      if (ImGui::IsItemActive() && dragging_ >= 0 && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
        movePoint(function, std::size_t(dragging_), value, alpha);
        c.edited = true;
      }
      if (!ImGui::IsItemActive()) dragging_ = -1;
      if (ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left) && hovered < 0) {
        const glm::dvec4 colour = function.evaluate(value);
        selected_ = int(addPoint(function, {.value = value, .rgba = glm::dvec4(glm::dvec3(colour), alpha)}));
        c.edited = true;
      }
      if (ImGui::IsItemHovered() && ImGui::IsMouseClicked(ImGuiMouseButton_Right) && hovered >= 0) {
        deletePoint(function, std::size_t(hovered));
        selected_ = -1;
        c.edited = true;
      }
    } catch (const Error& error) {
      refusal_ = error.what();
    }
    // The colours along the windowed values, under the curve.
    const ImVec2 bar(origin.x, origin.y + size.y + 2.0f);
    ImGui::Dummy(ImVec2(size.x, 10.0f));
    for (int x = 0; x < int(size.x); x += 2) {
      const glm::dvec4 rgba = function.evaluate((x + 1.0) / size.x);
      draw->AddRectFilled(ImVec2(bar.x + float(x), bar.y), ImVec2(bar.x + float(x + 2), bar.y + 8.0f), colourOf(rgba));
    }
  }

  void selectedPoint(PanelContext& c) {
    TransferFunction& function = c.settings.transferFunction;
    if (selected_ < 0 || selected_ >= int(function.points().size())) {
      if (!refusal_.empty()) ImGui::TextWrapped("%s", refusal_.c_str());
      return;
    }
    const ControlPoint& p = function.points()[selected_];
    float rgb[3] = {float(p.rgba.r), float(p.rgba.g), float(p.rgba.b)};
    float numbers[2] = {float(p.value), float(p.rgba.a)};
    try {
      if (ImGui::ColorEdit3("colour", rgb)) {
        recolourPoint(function, std::size_t(selected_), glm::dvec3(rgb[0], rgb[1], rgb[2]));
        c.edited = true;
      }
      if (ImGui::DragFloat2("value, opacity", numbers, 0.002f, 0.0f, 1.0f)) {
        movePoint(function, std::size_t(selected_), numbers[0], numbers[1]);
        c.edited = true;
      }
      if (ImGui::Button("delete point")) {
        deletePoint(function, std::size_t(selected_));
        selected_ = -1;
        c.edited = true;
      }
      refusal_.clear();
    } catch (const Error& error) {
      refusal_ = error.what();
    }
    if (!refusal_.empty()) ImGui::TextWrapped("%s", refusal_.c_str());
  }

  static constexpr float kWidth = 300.0f;
  int selected_ = -1;
  int dragging_ = -1;
  int handle_ = -1;
  std::string refusal_;
};

}  // namespace

std::unique_ptr<Panel> makeTransferPanel() { return std::make_unique<TransferPanel>(); }

}  // namespace voltra::view
