#include "gpu/context.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <optional>

#include "core/error.hpp"
#include "core/log.hpp"

namespace voltra::gpu {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data, void* userData) {
  // Warnings and errors count; info and verbose are the loader chatting.
  if (severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
    static_cast<ValidationLog*>(userData)->add(data->pMessage ? data->pMessage : "(no message)");
  }
  return VK_FALSE;
}

bool hasDeviceExtension(const vk::raii::PhysicalDevice& device, const char* name) {
  for (const auto& extension : device.enumerateDeviceExtensionProperties()) {
    if (std::strcmp(extension.extensionName, name) == 0) return true;
  }
  return false;
}

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

bool hasLayer(const vk::raii::Context& loader, const char* name) {
  for (const auto& layer : loader.enumerateInstanceLayerProperties()) {
    if (std::strcmp(layer.layerName, name) == 0) return true;
  }
  return false;
}

// A family that does compute and graphics; the spec guarantees such a family also
// transfers, so one queue serves every pass.
std::optional<uint32_t> universalQueueFamily(const vk::raii::PhysicalDevice& device) {
  const auto families = device.getQueueFamilyProperties();
  for (uint32_t i = 0; i < families.size(); ++i) {
    const auto flags = families[i].queueFlags;
    if ((flags & vk::QueueFlagBits::eCompute) && (flags & vk::QueueFlagBits::eGraphics)) return i;
  }
  return std::nullopt;
}

}  // namespace

Context::Context(const ContextOptions& options) {
  const uint32_t loaderVersion = loader_.enumerateInstanceVersion();
  if (loaderVersion < VK_API_VERSION_1_3) {
    fail("the Vulkan loader supports API ", VK_API_VERSION_MAJOR(loaderVersion), ".",
         VK_API_VERSION_MINOR(loaderVersion), "; voltra needs Vulkan 1.3");
  }

  std::vector<const char*> layers;
  std::vector<const char*> extensions;
  if (options.validation) {
    if (!hasLayer(loader_, kValidationLayer)) {
      fail("validation was requested but ", kValidationLayer,
           " is not installed (Debian: apt-get install vulkan-validationlayers)");
    }
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    validationEnabled_ = true;
  }

  for (const std::string& name : options.surfaceExtensions) extensions.push_back(name.c_str());

  const vk::ApplicationInfo appInfo{.pApplicationName = "voltra",
                                    .applicationVersion = VK_MAKE_API_VERSION(0, 0, 1, 0),
                                    .pEngineName = "voltra",
                                    .engineVersion = VK_MAKE_API_VERSION(0, 0, 1, 0),
                                    .apiVersion = VK_API_VERSION_1_3};
  const vk::DebugUtilsMessengerCreateInfoEXT messengerInfo{
      .messageSeverity =
          vk::DebugUtilsMessageSeverityFlagBitsEXT::eWarning | vk::DebugUtilsMessageSeverityFlagBitsEXT::eError,
      .messageType = vk::DebugUtilsMessageTypeFlagBitsEXT::eGeneral |
                     vk::DebugUtilsMessageTypeFlagBitsEXT::eValidation |
                     vk::DebugUtilsMessageTypeFlagBitsEXT::ePerformance,
      .pfnUserCallback = &onValidationMessage,
      .pUserData = &validationLog_};
  // Synchronization validation catches missing or wrong barriers, the class of bug that
  // a software driver executing in order never shows.
  const vk::ValidationFeatureEnableEXT enabledFeatures[] = {vk::ValidationFeatureEnableEXT::eSynchronizationValidation};
  const vk::ValidationFeaturesEXT validationFeatures{
      .pNext = &messengerInfo, .enabledValidationFeatureCount = 1, .pEnabledValidationFeatures = enabledFeatures};
  const vk::InstanceCreateInfo instanceInfo{
      .pNext = validationEnabled_ ? static_cast<const void*>(&validationFeatures) : nullptr,
      .pApplicationInfo = &appInfo,
      .enabledLayerCount = static_cast<uint32_t>(layers.size()),
      .ppEnabledLayerNames = layers.data(),
      .enabledExtensionCount = static_cast<uint32_t>(extensions.size()),
      .ppEnabledExtensionNames = extensions.data()};
  instance_ = vk::raii::Instance(loader_, instanceInfo);
  if (validationEnabled_) messenger_ = vk::raii::DebugUtilsMessengerEXT(instance_, messengerInfo);
  if (options.createSurface) surface_ = vk::raii::SurfaceKHR(instance_, options.createSurface(*instance_));

  // Device selection: by name (option, then $VOLTRA_DEVICE), else the first that computes.
  std::string wanted = options.deviceName;
  if (wanted.empty()) {
    if (const char* env = std::getenv("VOLTRA_DEVICE")) wanted = env;
  }
  std::string available;
  std::string unpresentable;  // devices passed over because their queue cannot present to the window
  for (auto& candidate : instance_.enumeratePhysicalDevices()) {
    const auto properties = candidate.getProperties();
    const std::string name = properties.deviceName.data();
    available += (available.empty() ? "" : ", ") + name;
    if (properties.apiVersion < VK_API_VERSION_1_3) continue;
    const auto family = universalQueueFamily(candidate);
    if (!family) continue;
    if (!wanted.empty() && lowercase(name).find(lowercase(wanted)) == std::string::npos) continue;
    // A window needs the same queue to present (one queue serves every pass).
    if (*surface_ && (!hasDeviceExtension(candidate, VK_KHR_SWAPCHAIN_EXTENSION_NAME) ||
                      !candidate.getSurfaceSupportKHR(*family, *surface_))) {
      unpresentable += (unpresentable.empty() ? "" : ", ") + name;
      continue;
    }
    physicalDevice_ = std::move(candidate);
    queueFamily_ = *family;
    deviceName_ = name;
    break;
  }
  if (!*physicalDevice_) {
    if (available.empty()) fail("no Vulkan device found (Debian: apt-get install mesa-vulkan-drivers for lavapipe)");
    if (!unpresentable.empty())
      fail("no Vulkan device's compute+graphics queue can present to the window; devices: ", unpresentable);
    if (!wanted.empty()) fail("no Vulkan 1.3 compute device matches '", wanted, "'; devices: ", available);
    fail("no Vulkan 1.3 device with a compute+graphics queue; devices: ", available);
  }

  const auto properties = physicalDevice_.getProperties();
  const auto maintenance3 =
      physicalDevice_.getProperties2<vk::PhysicalDeviceProperties2, vk::PhysicalDeviceMaintenance3Properties>()
          .get<vk::PhysicalDeviceMaintenance3Properties>();
  limits_ = {.maxImageDimension3D = properties.limits.maxImageDimension3D,
             .maxMemoryAllocationSize = maintenance3.maxMemoryAllocationSize,
             .maxStorageBufferRange = properties.limits.maxStorageBufferRange,
             .maxPushConstantsSize = properties.limits.maxPushConstantsSize,
             .maxComputeWorkGroupInvocations = properties.limits.maxComputeWorkGroupInvocations,
             .timestampPeriodNs = properties.limits.timestampPeriod,
             .timestampValidBits = physicalDevice_.getQueueFamilyProperties()[queueFamily_].timestampValidBits};
  limits_.pointSizeRange[0] = properties.limits.pointSizeRange[0];
  limits_.pointSizeRange[1] = properties.limits.pointSizeRange[1];
  limits_.pointSizeGranularity = properties.limits.pointSizeGranularity;
  limits_.lineWidthRange[0] = properties.limits.lineWidthRange[0];
  limits_.lineWidthRange[1] = properties.limits.lineWidthRange[1];
  limits_.lineWidthGranularity = properties.limits.lineWidthGranularity;
  if (limits_.timestampValidBits == 0 || !properties.limits.timestampComputeAndGraphics) {
    fail("device '", deviceName_, "' has no timestamp queries on its compute queue; voltra times every frame");
  }

  // Features: check what we enable, name what is missing.
  const auto supported = physicalDevice_.getFeatures2<vk::PhysicalDeviceFeatures2, vk::PhysicalDeviceVulkan12Features,
                                                      vk::PhysicalDeviceVulkan13Features>();
  if (!supported.get<vk::PhysicalDeviceVulkan13Features>().synchronization2) {
    fail("device '", deviceName_, "' lacks the synchronization2 feature");
  }
  // SPIR-V for Vulkan 1.3 gives workgroup sizes as specialization constants (LocalSizeId).
  if (!supported.get<vk::PhysicalDeviceVulkan13Features>().maintenance4) {
    fail("device '", deviceName_, "' lacks the maintenance4 feature");
  }
  if (!supported.get<vk::PhysicalDeviceVulkan12Features>().hostQueryReset) {
    fail("device '", deviceName_, "' lacks the hostQueryReset feature");
  }
  // Parameter blocks are read with the scalar layout, at C++'s member offsets (shaders/shared/bridge.h).
  if (!supported.get<vk::PhysicalDeviceVulkan12Features>().scalarBlockLayout) {
    fail("device '", deviceName_, "' lacks the scalarBlockLayout feature");
  }
  if (!supported.get<vk::PhysicalDeviceVulkan13Features>().dynamicRendering) {
    fail("device '", deviceName_, "' lacks the dynamicRendering feature");
  }
  const vk::PhysicalDeviceFeatures& core = supported.get<vk::PhysicalDeviceFeatures2>().features;
  // The geometry layer blends its attachments differently (colour over, depth moments added).
  if (!core.independentBlend) fail("device '", deviceName_, "' lacks the independentBlend feature");
  features_.largePoints = core.largePoints;
  features_.wideLines = core.wideLines;
  // Line modes: only where the extension is there (its features are then queried).
  const bool lineExtension = hasDeviceExtension(physicalDevice_, VK_EXT_LINE_RASTERIZATION_EXTENSION_NAME);
  if (lineExtension) {
    const auto lineModes =
        physicalDevice_.getFeatures2<vk::PhysicalDeviceFeatures2, vk::PhysicalDeviceLineRasterizationFeaturesEXT>()
            .get<vk::PhysicalDeviceLineRasterizationFeaturesEXT>();
    features_.rectangularLines = lineModes.rectangularLines;
    features_.bresenhamLines = lineModes.bresenhamLines;
    features_.smoothLines = lineModes.smoothLines;
  }
  vk::StructureChain<vk::PhysicalDeviceFeatures2, vk::PhysicalDeviceVulkan12Features,
                     vk::PhysicalDeviceVulkan13Features, vk::PhysicalDeviceLineRasterizationFeaturesEXT>
      enabled;
  enabled.get<vk::PhysicalDeviceFeatures2>().features.independentBlend = VK_TRUE;
  enabled.get<vk::PhysicalDeviceFeatures2>().features.largePoints = features_.largePoints;
  enabled.get<vk::PhysicalDeviceFeatures2>().features.wideLines = features_.wideLines;
  enabled.get<vk::PhysicalDeviceVulkan13Features>().dynamicRendering = VK_TRUE;
  auto& enabledLines = enabled.get<vk::PhysicalDeviceLineRasterizationFeaturesEXT>();
  enabledLines.rectangularLines = features_.rectangularLines;
  enabledLines.bresenhamLines = features_.bresenhamLines;
  enabledLines.smoothLines = features_.smoothLines;
  if (!lineExtension) enabled.unlink<vk::PhysicalDeviceLineRasterizationFeaturesEXT>();
  std::vector<const char*> deviceExtensions;
  if (lineExtension) deviceExtensions.push_back(VK_EXT_LINE_RASTERIZATION_EXTENSION_NAME);
  if (*surface_) deviceExtensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  enabled.get<vk::PhysicalDeviceVulkan12Features>().hostQueryReset = VK_TRUE;
  enabled.get<vk::PhysicalDeviceVulkan12Features>().scalarBlockLayout = VK_TRUE;
  enabled.get<vk::PhysicalDeviceVulkan13Features>().synchronization2 = VK_TRUE;
  enabled.get<vk::PhysicalDeviceVulkan13Features>().maintenance4 = VK_TRUE;

  const float priority = 1.0f;
  const vk::DeviceQueueCreateInfo queueInfo{
      .queueFamilyIndex = queueFamily_, .queueCount = 1, .pQueuePriorities = &priority};
  const vk::DeviceCreateInfo deviceInfo{.pNext = &enabled.get<vk::PhysicalDeviceFeatures2>(),
                                        .queueCreateInfoCount = 1,
                                        .pQueueCreateInfos = &queueInfo,
                                        .enabledExtensionCount = static_cast<uint32_t>(deviceExtensions.size()),
                                        .ppEnabledExtensionNames = deviceExtensions.data()};
  device_ = vk::raii::Device(physicalDevice_, deviceInfo);
  queue_ = vk::raii::Queue(device_, queueFamily_, 0);
  allocator_ = std::make_unique<MemoryAllocator>(device_, physicalDevice_, limits_.maxMemoryAllocationSize);
  log::info("Vulkan device: ", driverDescription());
  log::debug("points ", limits_.pointSizeRange[0], "-", limits_.pointSizeRange[1], " px by ",
             limits_.pointSizeGranularity, ", lines ", limits_.lineWidthRange[0], "-", limits_.lineWidthRange[1],
             " px by ", limits_.lineWidthGranularity, "; largePoints ", features_.largePoints, ", wideLines ",
             features_.wideLines, ", line modes ", features_.rectangularLines, features_.bresenhamLines,
             features_.smoothLines);
}

Context::~Context() {
  if (*device_) device_.waitIdle();
  allocator_.reset();  // every allocation is returned by now; the blocks go before the device
}

std::string Context::driverDescription() const {
  const auto props =
      physicalDevice_.getProperties2<vk::PhysicalDeviceProperties2, vk::PhysicalDeviceDriverProperties>();
  const auto& driver = props.get<vk::PhysicalDeviceDriverProperties>();
  return concat(deviceName_, " (", driver.driverName.data(), " ", driver.driverInfo.data(), ")");
}

bool Context::supportsLinearFilter(vk::Format format) const {
  return supportsFormatFeatures(format, vk::FormatFeatureFlagBits::eSampledImageFilterLinear);
}

bool Context::supportsStorageImage(vk::Format format) const {
  return supportsFormatFeatures(format, vk::FormatFeatureFlagBits::eStorageImage);
}

bool Context::supportsFormatFeatures(vk::Format format, vk::FormatFeatureFlags features) const {
  return (physicalDevice_.getFormatProperties(format).optimalTilingFeatures & features) == features;
}

void Context::setObjectName(vk::ObjectType type, uint64_t handle, const std::string& name) const {
  if (!validationEnabled_) return;
  device_.setDebugUtilsObjectNameEXT({.objectType = type, .objectHandle = handle, .pObjectName = name.c_str()});
}

}  // namespace voltra::gpu
