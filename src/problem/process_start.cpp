#include "qmp/problem/process_start.h"

#include <fstream>
#include <sstream>

#if defined(__linux__)
#include <time.h>
#include <unistd.h>
#endif

namespace qmp::problem {

std::optional<unsigned long long> startTicksOf(const std::string& statLine) {
  const std::size_t close = statLine.rfind(')');
  if (close == std::string::npos) return std::nullopt;
  std::istringstream fields(statLine.substr(close + 1));
  std::string field;
  // Field 3 (the state) is the first after the name; the start time is 22.
  for (int i = 3; i <= 22; ++i)
    if (!(fields >> field)) return std::nullopt;
  if (field.empty() || field.size() > 19 ||
      field.find_first_not_of("0123456789") != std::string::npos)
    return std::nullopt;
  return std::stoull(field);
}

std::chrono::steady_clock::time_point processStart(std::chrono::steady_clock::time_point fallback) {
#if defined(__linux__)
  std::ifstream stat("/proc/self/stat");
  std::string line;
  if (!std::getline(stat, line)) return fallback;
  const std::optional<unsigned long long> ticks = startTicksOf(line);
  const long hz = sysconf(_SC_CLK_TCK);
  timespec boot{};
  if (!ticks || hz <= 0 || clock_gettime(CLOCK_BOOTTIME, &boot) != 0) return fallback;
  const auto now = std::chrono::steady_clock::now();
  const double sinceStart = static_cast<double>(boot.tv_sec) +
                            1e-9 * static_cast<double>(boot.tv_nsec) -
                            static_cast<double>(*ticks) / static_cast<double>(hz);
  if (!(sinceStart >= 0.0 && sinceStart < 60.0)) return fallback;
  return now - std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                   std::chrono::duration<double>(sinceStart));
#else
  return fallback;
#endif
}

}  // namespace qmp::problem
