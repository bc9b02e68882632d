#include "support/gpu_fixture.hpp"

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

void GpuTest::SetUp() {
  if (!sharedContext()) GTEST_SKIP() << "no Vulkan device: " << gpuUnavailableReason();
  sharedContext()->validationLog().clear();
}

void GpuTest::TearDown() {
  if (!sharedContext()) return;
  const auto messages = sharedContext()->validationLog().messages();
  for (const auto& message : messages) ADD_FAILURE() << "Vulkan validation: " << message;
  sharedContext()->validationLog().clear();
}

}  // namespace voltra::test
