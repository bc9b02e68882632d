// The rendering panel: mode, step, interpolation, classification, shading and its
// coefficients, the light, gradient opacity, jitter; the camera's reset, axis and patient
// views; screenshot and save.
#include <algorithm>

#include <imgui.h>

#include "scene/scene_enums.hpp"
#include "view/enum_combo.hpp"
#include "view/panel.hpp"

namespace voltra::view {
namespace {

bool inputPath(const char* label, std::string& path) {
  char buffer[512];
  std::snprintf(buffer, sizeof(buffer), "%s", path.c_str());
  if (!ImGui::InputText(label, buffer, sizeof(buffer))) return false;
  path = buffer;
  return true;
}

class RenderingPanel final : public Panel {
 public:
  void draw(PanelContext& c) override {
    ImGui::SetNextWindowPos(ImVec2(10 * c.uiScale, 10 * c.uiScale), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(250 * c.uiScale, 0), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Rendering")) {
      ImGui::End();
      return;
    }
    Scene& s = c.settings;
    c.edited |= enumCombo("mode", s.mode);
    float step = static_cast<float>(s.step);
    if (ImGui::SliderFloat("step (voxels)", &step, 0.0625f, 4.0f, "%.4f", ImGuiSliderFlags_Logarithmic)) {
      s.step = step;
      c.edited = true;
    }
    c.edited |= enumCombo("interpolation", s.interpolation);
    c.edited |= enumCombo("classification", s.classification);
    c.edited |= ImGui::Checkbox("shading", &s.shading.enabled);
    if (s.shading.enabled) {
      float k[4] = {float(s.shading.ka), float(s.shading.kd), float(s.shading.ks), float(s.shading.shininess)};
      if (ImGui::SliderFloat3("ka kd ks", k, 0.0f, 1.0f) | ImGui::SliderFloat("shininess", &k[3], 1.0f, 128.0f)) {
        s.shading.ka = k[0];
        s.shading.kd = k[1];
        s.shading.ks = k[2];
        s.shading.shininess = k[3];
        c.edited = true;
      }
    }
    if (s.shading.enabled || s.hasLines()) light(c);
    float gradientOpacity = float(s.gradientOpacity);
    if (ImGui::SliderFloat("gradient opacity", &gradientOpacity, 0.0f, 16.0f, "%.3f", ImGuiSliderFlags_Logarithmic)) {
      s.gradientOpacity = std::max(0.0f, gradientOpacity);
      c.edited = true;
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("extinction times clamp(|grad| x this, 0, 1); 0: off");
    c.edited |= ImGui::Checkbox("jitter", &s.jitter);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("jittered rays; still frames average seeds");
    ImGui::TextDisabled("step: change path; the others rebuild on release");
    ImGui::Separator();
    if (ImGui::Button("reset camera")) c.requests.resetCamera = true;
    static const char* kViews[] = {"+x", "-x", "+y", "-y", "+z", "-z"};
    for (int i = 0; i < 6; ++i) {
      if (i > 0) ImGui::SameLine();
      if (ImGui::Button(kViews[i])) c.requests.view = static_cast<AxisView>(i);
    }
    // Patient views only where the world axes are the patient's (the reader or the scene's
    // volume.patient_frame says so); elsewhere "anterior" would name nothing.
    if (s.volume.patientFrame.value_or(false)) {
      static const char* kPatient[] = {"A", "P", "L", "R", "S", "I"};
      for (int i = 0; i < 6; ++i) {
        if (i > 0) ImGui::SameLine();
        if (ImGui::Button(kPatient[i])) c.requests.patientView = static_cast<PatientView>(i);
        if (ImGui::IsItemHovered())
          ImGui::SetTooltip("from the patient's %s", std::string(patientViewName(PatientView(i))).c_str());
      }
    }
    ImGui::Separator();
    inputPath("##shot", c.screenshotPath);
    ImGui::SameLine();
    if (ImGui::Button("screenshot")) c.requests.screenshot = true;
    inputPath("##scene", c.scenePath);
    ImGui::SameLine();
    if (ImGui::Button("save scene")) c.requests.saveScene = true;
    ImGui::End();
  }

 private:
  // The light as the Scene models it: a headlight at the eye, or a direction towards the
  // light in world space. The sliders edit a draft that the settings take normalised (as
  // the scene parser keeps it), so that normalising does not move the other two sliders
  // under the drag.
  void light(PanelContext& c) {
    LightSettings& light = c.settings.light;
    c.edited |= enumCombo("light", light.type);
    if (light.type != LightType::kDirectional) return;
    if (!draftActive_) draft_ = glm::vec3(light.direction);
    const bool moved = ImGui::SliderFloat3("towards light", &draft_.x, -1.0f, 1.0f);
    draftActive_ = ImGui::IsItemActive();
    if (moved && glm::length(draft_) > 1e-3f) {
      light.direction = glm::normalize(glm::dvec3(draft_));
      c.edited = true;
    }
  }

  glm::vec3 draft_{0.0f, 0.0f, 1.0f};
  bool draftActive_ = false;
};

}  // namespace

std::unique_ptr<Panel> makeRenderingPanel() { return std::make_unique<RenderingPanel>(); }

}  // namespace voltra::view
