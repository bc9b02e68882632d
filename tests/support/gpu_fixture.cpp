#include "support/gpu_fixture.hpp"

#include <cstdlib>
#include <string>

namespace voltra::test {
namespace {

std::string gReason;

std::unique_ptr<gpu::Context> createContext() {
  try {
    return std::make_unique<gpu::Context>(gpu::ContextOptions{.validation = true});
  } catch (const std::exception& error) {
    gReason = error.what();
    return nullptr;
  }
}

}  // namespace

gpu::Context* sharedContext() {
  static std::unique_ptr<gpu::Context> context = createContext();
  return context.get();
}

const std::string& gpuUnavailableReason() { return gReason; }

bool gpuRequired() {
  const char* required = std::getenv("VOLTRA_REQUIRE_GPU");
  return required && std::string(required) == "1";
}

void GpuTest::SetUp() {
  if (!sharedContext()) {
    if (gpuRequired()) FAIL() << "no Vulkan device, and VOLTRA_REQUIRE_GPU=1: " << gpuUnavailableReason();
    GTEST_SKIP() << "no Vulkan device: " << gpuUnavailableReason();
  }
  sharedContext()->validationLog().clear();
}

void GpuTest::TearDown() {
  if (!sharedContext()) return;
  const auto messages = sharedContext()->validationLog().messages();
  for (const auto& message : messages) ADD_FAILURE() << "Vulkan validation: " << message;
  sharedContext()->validationLog().clear();
}

}  // namespace voltra::test
