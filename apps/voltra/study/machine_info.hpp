// The machine a study ran on, for its JSON and the accuracy report: CPU model and core
// count (from /proc/cpuinfo), the kernel, and the load average, since timings on a busy
// machine are not timings of the renderer alone.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace voltra::app {

struct MachineInfo {
  std::string cpuModel;  // "unknown" where /proc/cpuinfo does not say
  unsigned logicalCores = 0;
  std::string kernel;        // uname: system, release, machine
  double loadAverage1 = -1;  // -1 where /proc/loadavg is missing
};

MachineInfo describeMachine();
nlohmann::json machineJson(const MachineInfo& machine);

}  // namespace voltra::app
