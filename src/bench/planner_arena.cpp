#include "qmp/bench/planner_arena.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "file_actions.h"
#include "qmp/error.h"

extern char** environ;

namespace qmp::bench {

namespace fs = std::filesystem;

namespace {

/// The most of the tool's output kept for an error message.
constexpr std::size_t kMaxOutput = 64 * 1024;

/// Owns a file descriptor.
class Fd {
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() { reset(); }
  int get() const { return fd_; }
  void reset() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_;
};

using detail::FileActions;

struct ProcessResult {
  int status{0};       ///< as waitpid reports it
  std::string output;  ///< stdout and stderr together, the last kMaxOutput bytes
};

/// Runs `path` with `args` (args[0] is the program's name), stdin from
/// /dev/null, stdout and stderr into one pipe that is read to its end.
/// @returns an errno value in `error` when the process cannot be started.
ProcessResult runProcess(const std::string& path, const std::vector<std::string>& args,
                         int& error) {
  error = 0;
  ProcessResult result;
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    error = errno;
    return result;
  }
  Fd readEnd(fds[0]), writeEnd(fds[1]);

  FileActions actions;
  if (!actions.ok() ||
      posix_spawn_file_actions_addopen(actions.get(), STDIN_FILENO, "/dev/null", O_RDONLY, 0) ||
      posix_spawn_file_actions_adddup2(actions.get(), writeEnd.get(), STDOUT_FILENO) ||
      posix_spawn_file_actions_adddup2(actions.get(), writeEnd.get(), STDERR_FILENO)) {
    error = ENOMEM;
    return result;
  }
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);

  pid_t pid = -1;
  error = posix_spawn(&pid, path.c_str(), actions.get(), nullptr, argv.data(), environ);
  writeEnd.reset();  // the child holds its own copy; EOF comes when it exits
  if (error != 0) return result;

  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(readEnd.get(), buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    result.output.append(buffer, static_cast<std::size_t>(n));
    if (result.output.size() > 2 * kMaxOutput)
      result.output.erase(0, result.output.size() - kMaxOutput);
  }
  while (::waitpid(pid, &result.status, 0) < 0) {
    if (errno != EINTR) {
      error = errno;
      break;
    }
  }
  return result;
}

std::string lastLine(const std::string& text) {
  std::size_t end = text.find_last_not_of(" \t\r\n");
  if (end == std::string::npos) return {};
  const std::size_t begin = text.rfind('\n', end);
  return text.substr(begin == std::string::npos ? 0 : begin + 1,
                     end + 1 - (begin == std::string::npos ? 0 : begin + 1));
}

bool isExecutableFile(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

std::string prefix(const std::string& tool, const std::string& dbPath) {
  return "bench: " + tool + " could not write the Planner Arena database '" + dbPath + "'";
}

}  // namespace

std::string findExecutable(const std::string& program) {
  if (program.empty()) return {};
  if (program.find('/') != std::string::npos) return isExecutableFile(program) ? program : "";
  const char* path = std::getenv("PATH");
  const std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t begin = 0;
  for (;;) {
    const std::size_t end = dirs.find(':', begin);
    std::string dir =
        dirs.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
    if (dir.empty()) dir = ".";  // an empty PATH entry is the working directory
    const std::string candidate = dir + "/" + program;
    if (isExecutableFile(candidate)) return candidate;
    if (end == std::string::npos) return {};
    begin = end + 1;
  }
}

std::string requireStatisticsTool(const std::string& dbPath, const std::string& tool) {
  const std::string found = findExecutable(tool);
  if (found.empty())
    throw InputError("bench: " + tool +
                     " was not found (on PATH), so the Planner Arena database '" + dbPath +
                     "' cannot be written; install Debian's package ompl-demos " +
                     "(apt-get install ompl-demos), or pass --db '' to skip the database");
  return found;
}

void writePlannerArenaDb(const std::string& logPath, const std::string& dbPath,
                         const std::string& tool) {
  writePlannerArenaDb(std::vector<std::string>{logPath}, dbPath, tool);
}

void writePlannerArenaDb(const std::vector<std::string>& logPaths, const std::string& dbPath,
                         const std::string& tool) {
  const std::string program = requireStatisticsTool(dbPath, tool);
  std::error_code ec;
  if (fs::is_directory(dbPath, ec)) throw InputError(prefix(tool, dbPath) + ": it is a directory");
  // OMPL 1.5.2's tool overwrites without -a, older ones append: remove it
  // so that the database holds this log only.
  fs::remove(dbPath, ec);
  if (ec)
    throw InputError(prefix(tool, dbPath) + ": cannot remove the existing file: " + ec.message());

  int error = 0;
  std::vector<std::string> args{tool};
  args.insert(args.end(), logPaths.begin(), logPaths.end());
  args.insert(args.end(), {"-d", dbPath});
  const ProcessResult run = runProcess(program, args, error);
  if (error != 0)
    throw InputError(prefix(tool, dbPath) + ": cannot run " + program + ": " +
                     std::strerror(error));
  std::string why;
  if (WIFSIGNALED(run.status))
    why = "killed by signal " + std::to_string(WTERMSIG(run.status));
  else if (!WIFEXITED(run.status) || WEXITSTATUS(run.status) != 0)
    why = "exit status " + std::to_string(WIFEXITED(run.status) ? WEXITSTATUS(run.status) : -1);
  else if (!fs::is_regular_file(dbPath, ec) || fs::file_size(dbPath, ec) == 0)
    why = "it exited with status 0 but wrote no database";
  if (why.empty()) return;
  const std::string said = lastLine(run.output);
  std::string from = "'" + (logPaths.empty() ? std::string() : logPaths.front()) + "'";
  if (logPaths.size() > 1) from += " and " + std::to_string(logPaths.size() - 1) + " more logs";
  throw InputError(prefix(tool, dbPath) + " from " + from + ": " + why +
                   (said.empty() ? "" : ": " + said));
}

}  // namespace qmp::bench
