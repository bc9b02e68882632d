// Runs the voltra binary the way a user's shell does, capturing what it prints.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

namespace voltra::test {

struct CommandResult {
  int exitCode = -1;   // -1 when the process did not exit normally (a crash fails every check)
  std::string output;  // stdout and stderr together
};

// A shell command line, its stderr joined to stdout.
inline CommandResult runCommand(const std::string& commandLine) {
  const std::string command = commandLine + " 2>&1";
  CommandResult run;
  FILE* pipe = popen(command.c_str(), "r");
  char buffer[4096];
  while (pipe && fgets(buffer, sizeof(buffer), pipe)) run.output += buffer;
  const int status = pipe ? pclose(pipe) : -1;
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

inline CommandResult runVoltra(const std::string& arguments) {
  // Appended rather than chained with +, where g++ 12 warns falsely of -Warray-bounds.
  std::string command = VOLTRA_BINARY;
  command += ' ';
  command += arguments;
  return runCommand(command);
}

// A fresh folder per test, named after it, removed afterwards.
inline std::filesystem::path makeTestDirectory(const std::string& prefix) {
  const std::filesystem::path directory =
      std::filesystem::temp_directory_path() /
      (prefix + std::to_string(::getpid()) + "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(directory);
  std::filesystem::create_directories(directory);
  return directory;
}

}  // namespace voltra::test
