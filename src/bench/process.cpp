#include "qmp/bench/process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "file_actions.h"
#include "qmp/error.h"

extern char** environ;

namespace qmp::bench {

namespace {

using detail::FileActions;

}  // namespace

ChildProcess::ChildProcess(const std::string& program, const std::vector<std::string>& args,
                           const std::string& outputPath) {
  const int out = ::open(outputPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (out < 0) throw InputError("cannot write '" + outputPath + "': " + std::strerror(errno));
  FileActions actions;
  const bool ok = actions.ok() &&
                  posix_spawn_file_actions_addopen(actions.get(), STDIN_FILENO, "/dev/null",
                                                   O_RDONLY, 0) == 0 &&
                  posix_spawn_file_actions_adddup2(actions.get(), out, STDOUT_FILENO) == 0 &&
                  posix_spawn_file_actions_adddup2(actions.get(), out, STDERR_FILENO) == 0;
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const int error =
      ok ? posix_spawn(&pid_, program.c_str(), actions.get(), nullptr, argv.data(), environ)
         : ENOMEM;
  ::close(out);
  if (error != 0) {
    pid_ = -1;
    throw InputError("cannot run '" + program + "': " + std::strerror(error));
  }
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept : pid_(other.pid_) { other.pid_ = -1; }

ChildProcess::~ChildProcess() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGTERM);
  wait();
}

int ChildProcess::wait() {
  if (pid_ <= 0) return -1;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0) {
    if (errno != EINTR) {
      pid_ = -1;
      return -1;
    }
  }
  pid_ = -1;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

std::string ownExecutable() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw InputError("cannot find the running executable (/proc/self/exe): " + ec.message());
  return self.string();
}

}  // namespace qmp::bench
