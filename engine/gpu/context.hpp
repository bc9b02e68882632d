// The Vulkan context: instance, optional validation, the chosen physical device, one
// logical device with one queue that does compute, graphics and transfer, and the
// memory allocator. Offscreen by default; given a window's surface (the viewer), the
// queue must also present to it and the device gains VK_KHR_swapchain. Graphics passes
// use dynamic rendering (Vulkan 1.3); only the viewer's overlay has a render pass.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "gpu/allocator.hpp"
#include "gpu/validation_log.hpp"
#include "gpu/vk.hpp"

namespace voltra::gpu {

struct ContextOptions {
  bool validation = false;  // Khronos validation + synchronization validation, messages collected
  std::string deviceName;   // substring of the device name; empty: $VOLTRA_DEVICE, else first
  // A window to present to: the instance extensions its surface needs, and the function
  // that makes the surface once the instance exists (the context then owns it). Empty:
  // offscreen, no surface, no swapchain extension.
  std::vector<std::string> surfaceExtensions;
  std::function<VkSurfaceKHR(VkInstance)> createSurface;
};

// What the renderer needs to know about the device, read once.
struct DeviceLimits {
  uint32_t maxImageDimension3D = 0;
  vk::DeviceSize maxMemoryAllocationSize = 0;
  vk::DeviceSize maxStorageBufferRange = 0;
  uint32_t maxPushConstantsSize = 0;
  uint32_t maxComputeWorkGroupInvocations = 0;
  double timestampPeriodNs = 0.0;
  uint32_t timestampValidBits = 0;
  // Rasterization of points and lines (the splat and line passes).
  float pointSizeRange[2] = {1.0f, 1.0f};
  float pointSizeGranularity = 1.0f;
  float lineWidthRange[2] = {1.0f, 1.0f};
  float lineWidthGranularity = 1.0f;
};

// Optional features, enabled where the device has them; a pipeline that needs a missing one
// is an error naming it.
struct DeviceFeatures {
  bool largePoints = false;       // point sizes above 1
  bool wideLines = false;         // line widths other than 1
  bool rectangularLines = false;  // VK_EXT_line_rasterization's modes
  bool bresenhamLines = false;
  bool smoothLines = false;
};

class Context {
 public:
  explicit Context(const ContextOptions& options = {});
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  ~Context();

  const vk::raii::Instance& instance() const { return instance_; }
  const vk::raii::Device& device() const { return device_; }
  const vk::raii::PhysicalDevice& physicalDevice() const { return physicalDevice_; }
  const vk::raii::Queue& queue() const { return queue_; }
  uint32_t queueFamily() const { return queueFamily_; }
  const DeviceLimits& limits() const { return limits_; }
  const DeviceFeatures& features() const { return features_; }
  const std::string& deviceName() const { return deviceName_; }
  std::string driverDescription() const;
  MemoryAllocator& allocator() { return *allocator_; }
  ValidationLog& validationLog() { return validationLog_; }
  bool validationEnabled() const { return validationEnabled_; }
  // The window's surface; null for an offscreen context.
  vk::SurfaceKHR surface() const { return *surface_; }

  // True where the format can be sampled with linear filtering in optimal tiling.
  bool supportsLinearFilter(vk::Format format) const;
  bool supportsStorageImage(vk::Format format) const;
  // True where the format has every one of `features` in optimal tiling.
  bool supportsFormatFeatures(vk::Format format, vk::FormatFeatureFlags features) const;

  // Debug name for a handle; a no-op without validation (the extension is not loaded).
  template <typename Handle>
  void setName(const Handle& handle, const std::string& name) const {
    setObjectName(Handle::objectType, reinterpret_cast<uint64_t>(static_cast<typename Handle::CType>(handle)), name);
  }

 private:
  void setObjectName(vk::ObjectType type, uint64_t handle, const std::string& name) const;

  // Member order is construction order; destruction runs in reverse, device before instance.
  ValidationLog validationLog_;
  bool validationEnabled_ = false;
  vk::raii::Context loader_;
  vk::raii::Instance instance_{nullptr};
  vk::raii::DebugUtilsMessengerEXT messenger_{nullptr};
  vk::raii::SurfaceKHR surface_{nullptr};
  vk::raii::PhysicalDevice physicalDevice_{nullptr};
  uint32_t queueFamily_ = 0;
  std::string deviceName_;
  DeviceLimits limits_;
  DeviceFeatures features_;
  vk::raii::Device device_{nullptr};
  vk::raii::Queue queue_{nullptr};
  std::unique_ptr<MemoryAllocator> allocator_;
};

}  // namespace voltra::gpu
