/// @file
/// @brief An output file that is written in full or not at all.
#pragma once

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "qmp/error.h"

namespace qmp::cli {

/// The text goes to a temporary file beside `path` (opened at construction,
/// so that an unwritable place fails before a long run), which commit()
/// renames over `path`. Destroyed without commit(), for example when an
/// exception leaves the command, it removes the temporary file: `path` is
/// never left empty or truncated.
class OutputFile {
 public:
  /// `what` names the content in messages ("the path").
  OutputFile(std::string path, std::string what)
      : path_(std::move(path)),
        what_(std::move(what)),
        temporary_(path_ + ".tmp" + std::to_string(::getpid())) {
    std::error_code ec;
    if (std::filesystem::is_directory(path_, ec))
      throw InputError("cannot write " + what_ + " to '" + path_ + "': it is a directory");
    file_.open(temporary_, std::ios::binary);
    if (!file_) throw InputError("cannot write " + what_ + " to '" + path_ + "'");
  }
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile() {
    if (committed_) return;
    file_.close();
    std::remove(temporary_.c_str());
  }

  void commit(const std::string& text) {
    const bool written = static_cast<bool>(file_ << text << std::flush);
    file_.close();
    if (!written || std::rename(temporary_.c_str(), path_.c_str()) != 0)
      throw InputError("cannot write " + what_ + " to '" + path_ + "'");
    committed_ = true;
  }

 private:
  std::string path_, what_, temporary_;
  std::ofstream file_;
  bool committed_{false};
};

}  // namespace qmp::cli
