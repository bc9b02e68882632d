// Collects what the validation layers report, so a test can fail on the first message
// and a CLI run can print them. Thread-safe: the layers may call from any thread.
#pragma once

#include <cstddef>
#include <mutex>
#include <string>
#include <vector>

namespace voltra::gpu {

class ValidationLog {
 public:
  void add(std::string message);
  std::size_t count() const;
  std::vector<std::string> messages() const;
  void clear();

 private:
  mutable std::mutex mutex_;
  std::vector<std::string> messages_;
};

}  // namespace voltra::gpu
