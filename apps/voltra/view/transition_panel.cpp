// The transitions panel (scenes with `animation`): t as a slider and as k of t = k / 2^24,
// stepped by 1, 2^8 and 2^16 (buttons and the mouse wheel over the slider), jumps to the
// previous and next level border (buttons, [ and ]), and play/pause at a speed. Each change
// edits the settings' k, which reaches the renderers through their change path
// (Renderer::setAnimationStep): nothing is rebuilt. Below, the transition's parameters
// (degree, delay, its attribute and order, easing, the PTF and its points): a rebuild.
#include <imgui.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "view/enum_combo.hpp"
#include "view/panel.hpp"
#include "view/ptf_edits.hpp"
#include "view/transition_steps.hpp"

namespace voltra::view {
namespace {

class TransitionPanel final : public Panel {
 public:
  void draw(PanelContext& c) override {
    if (!c.settings.animation) return;
    AnimationSettings& animation = *c.settings.animation;
    const uint32_t before = animation.k;
    if (ImGui::Begin("transition")) {
      float t = float(animation.t());
      if (ImGui::SliderFloat("t", &t, 0.0f, 1.0f, "%.6f"))
        animation.k = uint32_t(std::lround(double(t) * double(kTransitionSteps)));
      if (ImGui::IsItemHovered() && ImGui::GetIO().MouseWheel != 0.0f) {
        const int64_t step = ImGui::GetIO().KeyShift ? 1 << 16 : (ImGui::GetIO().KeyCtrl ? 1 : 1 << 8);
        animation.k = steppedK(animation.k, int64_t(ImGui::GetIO().MouseWheel) * step);
      }
      ImGui::Text("k = %u of 2^24", animation.k);
      for (const int64_t step : {int64_t(1) << 16, int64_t(1) << 8, int64_t(1)}) {
        ImGui::PushID(int(step));
        if (ImGui::Button("-")) animation.k = steppedK(animation.k, -step);
        ImGui::SameLine();
        if (ImGui::Button("+")) animation.k = steppedK(animation.k, step);
        ImGui::SameLine();
        ImGui::Text("%lld", static_cast<long long>(step));
        ImGui::PopID();
      }
      borders(c, animation);
      if (ImGui::Button(playing_ ? "pause" : "play")) playing_ = !playing_;
      ImGui::SameLine();
      ImGui::SliderFloat("speed (t/s)", &speed_, -0.5f, 0.5f, "%.3f");
      if (playing_) {
        animation.k = playedK(animation.k, speed_, c.status.loopMs);
        if ((speed_ > 0.0f && animation.k == kTransitionSteps) || (speed_ < 0.0f && animation.k == 0)) playing_ = false;
      }
      parameters(c, animation);
    }
    ImGui::End();
    c.edited = c.edited || animation.k != before;
  }

 private:
  // Jumps to the previous or next k at which a level departs or arrives (nextBorderK); the
  // keys act while no text field has the keyboard. Dear ImGui 1.86's GLFW backend indexes
  // KeysDown by GLFW key code.
  static void borders(PanelContext& c, AnimationSettings& animation) {
    if (!c.transition) {
      ImGui::TextDisabled("level borders: once the renderer is built");
      return;
    }
    const bool keys = !ImGui::GetIO().WantTextInput;
    int direction = 0;
    if (ImGui::Button("< border") || (keys && ImGui::IsKeyPressed(GLFW_KEY_LEFT_BRACKET))) direction = -1;
    ImGui::SameLine();
    if (ImGui::Button("border >") || (keys && ImGui::IsKeyPressed(GLFW_KEY_RIGHT_BRACKET))) direction = 1;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("the next k at which a level departs or arrives ([ and ])");
    if (direction != 0) {
      if (const std::optional<uint32_t> k = nextBorderK(*c.transition, animation.k, direction)) animation.k = *k;
    }
    const anim::MovedLevels moved = anim::movedLevelsAt(*c.transition, animation.k);
    ImGui::SameLine();
    ImGui::Text("%u departed, %u arrived of %d", moved.departed, moved.arrived, c.transition->levels);
  }

  // Everything here builds the transition again (the renderers are rebuilt on release).
  static void parameters(PanelContext& c, AnimationSettings& animation) {
    if (!ImGui::CollapsingHeader("parameters (rebuild)", ImGuiTreeNodeFlags_DefaultOpen)) return;
    bool edited = false;
    if (!animation.endpoints) {
      edited |= ImGui::SliderInt("degree", &animation.degree, 1, 3);
    } else {
      ImGui::TextDisabled("degree 1: weight states move on straight lines");
    }
    edited |= enumCombo("delay by", animation.delay.attribute);
    edited |= enumCombo("order", animation.delay.order);
    bool optimal = !animation.delay.value;
    if (ImGui::Checkbox("optimal delay", &optimal)) {
      animation.delay.value = optimal ? std::nullopt : std::optional<double>(0.0);
      edited = true;
    }
    if (animation.delay.value) {
      float d = float(*animation.delay.value);
      if (ImGui::DragFloat("delay d", &d, 0.1f, 0.0f, 1e6f, "%.2f", ImGuiSliderFlags_AlwaysClamp)) {
        animation.delay.value = double(d);
        edited = true;
      }
    }
    edited |= enumCombo("easing", animation.easing);
    if (enumCombo("ptf", animation.ptf)) {
      if (animation.ptf == PtfKind::kPoints) animation.ptfPoints = ptfPointsOrIdentity(animation.ptfPoints);
      edited = true;
    }
    if (animation.ptf == PtfKind::kCdf) {
      float share = float(animation.ptfUniformShare);
      if (ImGui::SliderFloat("uniform share", &share, 0.0f, 1.0f)) {
        animation.ptfUniformShare = share;
        edited = true;
      }
    }
    if (animation.ptf == PtfKind::kPoints) edited |= ptfPoints(animation.ptfPoints);
    c.edited |= edited;
  }

  // The drawn PTF's inner points as (t, t') pairs; the ends (0, 0) and (1, 1) stay.
  static bool ptfPoints(std::vector<glm::dvec2>& points) {
    bool edited = false;
    for (std::size_t i = 1; i + 1 < points.size(); ++i) {
      ImGui::PushID(int(i));
      float p[2] = {float(points[i].x), float(points[i].y)};
      if (ImGui::SliderFloat2("t, t'", p, 0.0f, 1.0f, "%.3f")) {
        points = movePtfPoint(points, i, {p[0], p[1]});
        edited = true;
      }
      ImGui::SameLine();
      if (ImGui::SmallButton("x")) {
        points = removePtfPoint(points, i);
        edited = true;
      }
      ImGui::PopID();
    }
    if (ImGui::Button("add a point")) {
      points = insertPtfPoint(points);
      edited = true;
    }
    return edited;
  }

  bool playing_ = false;
  float speed_ = 0.1f;
};

}  // namespace

std::unique_ptr<Panel> makeTransitionPanel() { return std::make_unique<TransitionPanel>(); }

}  // namespace voltra::view
