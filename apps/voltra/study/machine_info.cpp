#include "study/machine_info.hpp"

#include <fstream>
#include <thread>

#include <sys/utsname.h>

namespace voltra::app {

MachineInfo describeMachine() {
  MachineInfo machine;
  machine.cpuModel = "unknown";
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.rfind("model name", 0) != 0) continue;
    const auto colon = line.find(':');
    if (colon != std::string::npos && colon + 2 <= line.size()) machine.cpuModel = line.substr(colon + 2);
    break;
  }
  machine.logicalCores = std::thread::hardware_concurrency();
  utsname names{};
  if (uname(&names) == 0) machine.kernel = std::string(names.sysname) + " " + names.release + " " + names.machine;
  std::ifstream load("/proc/loadavg");
  if (!(load >> machine.loadAverage1)) machine.loadAverage1 = -1;
  return machine;
}

nlohmann::json machineJson(const MachineInfo& machine) {
  nlohmann::json out = {{"cpu", machine.cpuModel}, {"logical_cores", machine.logicalCores}, {"kernel", machine.kernel}};
  if (machine.loadAverage1 >= 0) out["load_average_1min"] = machine.loadAverage1;
  return out;
}

}  // namespace voltra::app
