/// @file
/// @brief Child processes for campaigns: started without a shell, waited for.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace qmp::bench {

/// A child started with posix_spawn: stdin from /dev/null, stdout and
/// stderr to `outputPath` (truncated). Destroying one that still runs
/// sends it SIGTERM and waits for it, so that none outlives its owner.
class ChildProcess {
 public:
  /// @throws InputError when the output file cannot be opened or the
  /// program cannot be started (naming both).
  ChildProcess(const std::string& program, const std::vector<std::string>& args,
               const std::string& outputPath);
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&&) = delete;
  ~ChildProcess();

  /// Waits for the child; its exit status (128 + signal when killed).
  int wait();

 private:
  pid_t pid_{-1};
};

/// The running program's own executable (/proc/self/exe), for children of
/// the same binary. @throws InputError when it cannot be read.
std::string ownExecutable();

}  // namespace qmp::bench
