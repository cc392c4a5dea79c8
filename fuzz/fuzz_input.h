// What the harnesses share: a scratch folder per process, where each input
// is written as a file (the readers take paths) beside links to the small
// files that the seed inputs name (URDFs, meshes).
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

namespace qmp::fuzz {

class Scratch {
 public:
  /// Links every entry of each of `dataDirs` into the folder.
  Scratch(const std::string& harness, const std::vector<std::string>& dataDirs)
      : dir_(std::filesystem::temp_directory_path() /
             ("qmp_fuzz_" + harness + "_" + std::to_string(::getpid()))) {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
    std::filesystem::create_directories(dir_);
    for (const std::string& data : dataDirs) {
      for (const auto& entry : std::filesystem::directory_iterator(data)) {
        std::filesystem::create_symlink(entry.path(), dir_ / entry.path().filename(), ec);
      }
    }
  }
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;

  /// Writes the input as `name` in the folder and returns its path.
  std::string write(const std::string& name, const std::uint8_t* data, std::size_t size) const {
    const std::filesystem::path path = dir_ / name;
    std::ofstream(path, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path.string();
  }

  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
};

}  // namespace qmp::fuzz
