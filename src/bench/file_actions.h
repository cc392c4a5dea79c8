// Private to bench/: the file actions of posix_spawn, owned.
#pragma once

#include <spawn.h>

namespace qmp::bench::detail {

/// Owns a posix_spawn_file_actions_t.
class FileActions {
 public:
  FileActions() : ok_(posix_spawn_file_actions_init(&actions_) == 0) {}
  FileActions(const FileActions&) = delete;
  FileActions& operator=(const FileActions&) = delete;
  ~FileActions() {
    if (ok_) posix_spawn_file_actions_destroy(&actions_);
  }
  bool ok() const { return ok_; }
  posix_spawn_file_actions_t* get() { return &actions_; }

 private:
  posix_spawn_file_actions_t actions_{};
  bool ok_;
};

}  // namespace qmp::bench::detail
