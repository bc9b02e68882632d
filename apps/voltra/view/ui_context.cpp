#include "view/ui_context.hpp"

#include <cmath>

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_vulkan.h>

#include "core/error.hpp"
#include "view/ui_scale.hpp"

namespace voltra::view {

UiContext::UiContext(Window& window, double scale) : scale_(float(scale)) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGui::GetStyle().ScaleAllSizes(scale_);
  // The default font (13 px at scale 1) rasterised at its size in framebuffer pixels and drawn
  // at 1 / ratio, since Dear ImGui multiplies screen units by the framebuffer's pixel ratio.
  const float ratio = float(pixelRatio(window.framebufferSize(), window.windowSize()));
  ImFontConfig font;
  font.SizePixels = std::round(13.0f * scale_ * ratio);
  io.Fonts->AddFontDefault(&font);
  io.FontGlobalScale = 1.0f / ratio;
  if (!ImGui_ImplGlfw_InitForVulkan(window.handle(), true)) {
    ImGui::DestroyContext();
    fail("Dear ImGui's GLFW backend did not initialise");
  }
}

UiContext::~UiContext() {
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void UiContext::newFrame() {
  ImGui_ImplVulkan_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

bool UiContext::wantsMouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool UiContext::wantsKeyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }

}  // namespace voltra::view
