#include "qmp/bench/merge.h"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "qmp/error.h"

namespace qmp::bench {

namespace {

const char* const kProblemIndexKey = "problem index INTEGER";
const char* const kProblemsKey = "problems INTEGER";
const char* const kPlannersKey = "planners TEXT";
const char* const kPlannerIdsKey = "planner ids TEXT";
const char* const kRunIndexKey = "run index INTEGER";

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> items;
  std::istringstream in(s);
  for (std::string item; std::getline(in, item, ',');) items.push_back(item);
  return items;
}

std::string property(const SourcedLog& log, const char* key) {
  const auto it = log.exp.properties.find(key);
  if (it == log.exp.properties.end())
    throw InputError("merge: " + log.source + ": no experiment property '" + key +
                     "': not a log of 'qmp bench'");
  return it->second;
}

std::size_t index(const std::string& value, const SourcedLog& log, const char* key) {
  if (value.empty() || value.size() > 9 ||
      value.find_first_not_of("0123456789") != std::string::npos)
    throw InputError("merge: " + log.source + ": " + key + " is '" + value + "', not an index");
  return std::stoul(value);
}

std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

/// The fields that make logs one campaign's (with the problem's for `sameProblem`).
std::vector<std::pair<std::string, std::string>> identity(const SourcedLog& log, bool sameProblem) {
  std::vector<std::pair<std::string, std::string>> fields = {
      {"problems", property(log, kProblemsKey)},
      {"planners", property(log, kPlannersKey)},
      {"random seed", std::to_string(log.exp.seed)},
      {"seconds per run", number(log.exp.timeLimit)},
      {"runs per planner", std::to_string(log.exp.runCount)}};
  if (sameProblem) {
    fields.emplace_back("experiment", log.exp.name);
    fields.emplace_back("planner ids", property(log, kPlannerIdsKey));
    fields.emplace_back("MB per run", number(log.exp.memoryLimit));
    for (const auto& [key, value] : log.exp.properties) fields.emplace_back(key, value);
  }
  return fields;
}

void requireSame(const SourcedLog& a, const SourcedLog& b, bool sameProblem) {
  const auto fa = identity(a, sameProblem), fb = identity(b, sameProblem);
  for (std::size_t i = 0; i < fa.size() && i < fb.size(); ++i)
    if (fa[i] != fb[i])
      throw InputError("merge: " + b.source + ": '" + fb[i].first + "' is '" + fb[i].second +
                       "', but '" + fa[i].second + "' in " + a.source +
                       ": the logs are of different campaigns");
  if (fa.size() != fb.size())
    throw InputError("merge: " + b.source + " and " + a.source +
                     " have different experiment properties");
}

struct RunRef {
  const SourcedLog* log;
  const LogPlanner* block;
  std::size_t row;
};

/// One planner's runs from every log of a problem, by run index.
LogPlanner mergePlanner(const std::string& id, const std::vector<const SourcedLog*>& group,
                        unsigned runCount, const std::string& problem) {
  std::map<unsigned, RunRef> byIndex;
  for (const SourcedLog* log : group)
    for (const LogPlanner& block : log->exp.planners) {
      if (block.name != id) continue;
      if (block.hasProgress && block.progress.size() != block.runs.size())
        throw InputError("merge: " + log->source + ": planner " + id + " has " +
                         std::to_string(block.runs.size()) + " runs but progress data of " +
                         std::to_string(block.progress.size()));
      for (std::size_t row = 0; row < block.runs.size(); ++row) {
        const auto it = block.runs[row].find(kRunIndexKey);
        if (it == block.runs[row].end())
          throw InputError("merge: " + log->source + ": a run of " + id +
                           " has no 'run index': not a log of 'qmp bench'");
        const std::size_t r = index(it->second, *log, kRunIndexKey);
        if (r >= runCount)
          throw InputError("merge: " + log->source + ": " + id + " run " + std::to_string(r) +
                           " is beyond the " + std::to_string(runCount) + " runs per planner");
        const auto [at, inserted] =
            byIndex.emplace(static_cast<unsigned>(r), RunRef{log, &block, row});
        if (!inserted)
          throw InputError("merge: " + problem + ", " + id + ": run " + std::to_string(r) +
                           " is in both " + at->second.log->source + " and " + log->source +
                           " (a shard given twice?)");
      }
    }
  for (unsigned r = 0; r < runCount; ++r)
    if (!byIndex.count(r))
      throw InputError("merge: " + problem + ", " + id + ": run " + std::to_string(r) + " of " +
                       std::to_string(runCount) + " is in none of the logs (a shard missing?)");
  LogPlanner merged;
  merged.name = id;
  merged.common = byIndex.at(0).block->common;
  for (const auto& [r, ref] : byIndex) {
    merged.runs.push_back(ref.block->runs[ref.row]);
    if (ref.block->hasProgress) {
      merged.hasProgress = true;
      merged.progressNames = ref.block->progressNames;
    }
  }
  if (merged.hasProgress)
    for (const auto& [r, ref] : byIndex)
      merged.progress.push_back(ref.block->hasProgress ? ref.block->progress[ref.row] : "");
  return merged;
}

LogExperiment mergeProblem(const std::vector<const SourcedLog*>& group) {
  const SourcedLog& first = *group.front();
  LogExperiment exp = first.exp;
  exp.planners.clear();
  exp.totalDuration = 0.0;
  std::set<std::string> hosts;
  std::string hostList;
  bool haveStart = false;
  const SourcedLog* setupFrom = nullptr;
  const std::vector<std::string> ids = split(property(first, kPlannerIdsKey));
  for (const SourcedLog* log : group) {
    exp.totalDuration += log->exp.totalDuration;
    if (!log->exp.planners.empty() && hosts.insert(log->exp.host).second)
      hostList += (hostList.empty() ? "" : ",") + log->exp.host;
    if (!log->exp.planners.empty() && (!haveStart || log->exp.startTime < exp.startTime)) {
      exp.startTime = log->exp.startTime;
      haveStart = true;
    }
    // The setup text of the log with the problem's first run.
    for (const LogPlanner& block : log->exp.planners)
      if (!ids.empty() && block.name == ids[0])
        for (const auto& run : block.runs) {
          const auto it = run.find(kRunIndexKey);
          if (it != run.end() && it->second == "0") setupFrom = log;
        }
  }
  if (setupFrom) {
    exp.setupInfo = setupFrom->exp.setupInfo;
    exp.cpuInfo = setupFrom->exp.cpuInfo;
  }
  if (!hostList.empty()) exp.host = hostList;
  for (const std::string& id : ids)
    exp.planners.push_back(mergePlanner(id, group, exp.runCount, exp.name));
  return exp;
}

}  // namespace

std::vector<LogExperiment> mergeLogs(const std::vector<SourcedLog>& logs) {
  if (logs.empty()) throw InputError("merge: no logs to merge");
  std::map<std::size_t, std::vector<const SourcedLog*>> byProblem;
  for (const SourcedLog& log : logs) {
    requireSame(logs.front(), log, false);
    const std::size_t p = index(property(log, kProblemIndexKey), log, kProblemIndexKey);
    auto& group = byProblem[p];
    if (!group.empty()) requireSame(*group.front(), log, true);
    group.push_back(&log);
  }
  const std::size_t problems =
      index(property(logs.front(), kProblemsKey), logs.front(), kProblemsKey);
  std::vector<LogExperiment> merged;
  for (std::size_t p = 0; p < problems; ++p) {
    const auto it = byProblem.find(p);
    if (it == byProblem.end())
      throw InputError("merge: no log is of problem " + std::to_string(p) + " of " +
                       std::to_string(problems) + " (give every shard's logs of every problem)");
    merged.push_back(mergeProblem(it->second));
  }
  if (byProblem.size() > problems)
    throw InputError("merge: " + byProblem.rbegin()->second.front()->source + ": problem index " +
                     std::to_string(byProblem.rbegin()->first) + " is beyond the " +
                     std::to_string(problems) + " problems");
  return merged;
}

}  // namespace qmp::bench
