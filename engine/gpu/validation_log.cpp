#include "gpu/validation_log.hpp"

#include "core/log.hpp"

namespace voltra::gpu {

void ValidationLog::add(std::string message) {
  log::write(log::Level::kError, "Vulkan validation: " + message);
  std::lock_guard lock(mutex_);
  messages_.push_back(std::move(message));
}

std::size_t ValidationLog::count() const {
  std::lock_guard lock(mutex_);
  return messages_.size();
}

std::vector<std::string> ValidationLog::messages() const {
  std::lock_guard lock(mutex_);
  return messages_;
}

void ValidationLog::clear() {
  std::lock_guard lock(mutex_);
  messages_.clear();
}

}  // namespace voltra::gpu
