/// @file
/// @brief Converts an OMPL benchmark log into a Planner Arena SQLite database.
///
/// The conversion is OMPL's own: `ompl_benchmark_statistics LOG -d DB`, the
/// script of Debian's package ompl-demos (OMPL's ompl_benchmark_statistics.py),
/// run as a child process with its arguments as a vector, never through a
/// shell. Its output is captured and only shown when it fails.
#pragma once

#include <string>
#include <vector>

namespace qmp::bench {

/// The name the tool has on PATH in Debian's ompl-demos.
inline constexpr const char* kStatisticsTool = "ompl_benchmark_statistics";

/// `program` itself when it names a path (contains '/') to an executable
/// file, else the first executable file of that name on PATH; empty when
/// there is none.
std::string findExecutable(const std::string& program);

/// The full path of `tool`, checked before a long benchmark starts.
/// @throws InputError naming the tool and `dbPath` and saying to install
/// ompl-demos (or to pass --db '') when the tool is not found.
std::string requireStatisticsTool(const std::string& dbPath,
                                  const std::string& tool = kStatisticsTool);

/// Removes an existing file at `dbPath` (so that the database holds this
/// log only, whichever version of the tool runs), then runs
/// `tool logPath -d dbPath` and waits for it.
/// @throws InputError naming the tool and `dbPath` when the tool is
/// missing, cannot be started, exits with a non-zero status or by a signal
/// (the message ends with the last line it printed), or leaves no database;
/// or when `dbPath` is a directory or cannot be removed.
void writePlannerArenaDb(const std::string& logPath, const std::string& dbPath,
                         const std::string& tool = kStatisticsTool);

/// The same for several logs in one database (one experiment each, in order).
void writePlannerArenaDb(const std::vector<std::string>& logPaths, const std::string& dbPath,
                         const std::string& tool = kStatisticsTool);

}  // namespace qmp::bench
