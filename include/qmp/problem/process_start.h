/// @file
/// @brief When this process started, on std::chrono::steady_clock, so that
/// a command's time limit can count from its start: the dynamic loader and
/// static initialisation (tens of milliseconds on a loaded machine) before
/// main() included.
#pragma once

#include <chrono>
#include <optional>
#include <string>

namespace qmp::problem {

/// The start time of the process (field 22 of a /proc/PID/stat line, in
/// clock ticks since boot), or nothing if `statLine` is not such a line.
/// The command name (field 2) is in parentheses and may hold spaces and
/// parentheses itself; the fields are counted after its last ')'.
std::optional<unsigned long long> startTicksOf(const std::string& statLine);

/// The process's start on the steady clock: from /proc/self/stat and
/// CLOCK_BOOTTIME on Linux (the start is rounded down to a clock tick, 10
/// ms, so the time counted is never less than the process ran), else
/// `fallback`. A start that is not between 0 and 60 s ago gives `fallback`.
std::chrono::steady_clock::time_point processStart(std::chrono::steady_clock::time_point fallback);

}  // namespace qmp::problem
