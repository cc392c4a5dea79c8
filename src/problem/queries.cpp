#include "qmp/problem/queries.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "plan_detail.h"
#include "qmp/error.h"

namespace qmp::problem {

namespace {

/// `where` is "FILE: queries[i]" (or its name), for messages.
std::vector<double> readState(const YAML::Node& entry, const char* field, const std::string& where,
                              std::size_t dimension) {
  const YAML::Node node = entry[field];
  if (!node) throw InputError(where + ": field '" + field + "' is missing");
  if (!node.IsSequence())
    throw InputError(where + ": field '" + field + "' must be a list of " +
                     std::to_string(dimension) + " numbers");
  std::vector<double> values;
  for (std::size_t i = 0; i < node.size(); ++i) {
    double v = 0.0;
    try {
      v = node[i].as<double>();
    } catch (const YAML::Exception&) {
      throw InputError(where + ": field '" + field + "[" + std::to_string(i) +
                       "]' is not a number");
    }
    if (!std::isfinite(v))
      throw InputError(where + ": field '" + field + "[" + std::to_string(i) +
                       "]' is not a finite number");
    values.push_back(v);
  }
  if (values.size() != dimension)
    throw InputError(where + ": field '" + field + "' has " + std::to_string(values.size()) +
                     " values, the problem has " + std::to_string(dimension) + " coordinates");
  return values;
}

void checkSize(const Problem& problem, const Query& query) {
  if (query.start.size() != problem.start.size() || query.goal.size() != problem.start.size())
    throw InputError("planQueries: query '" + query.name + "' has " +
                     std::to_string(query.start.size()) + " start and " +
                     std::to_string(query.goal.size()) + " goal values, the problem has " +
                     std::to_string(problem.start.size()) + " coordinates");
}

/// Planners whose clearQuery() keeps their roadmaps. The others get a new
/// planner per query, which is what OMPL's default clearQuery() (clear())
/// amounts to, and avoids solving again after clear() (QRRT of OMPL 1.5.2
/// crashes on it).
bool keepsRoadmaps(const std::string& planner) {
  return planner == "qmp" || planner == "prm" || planner == "lazyprm" || planner == "qmpstar" ||
         planner == "prmstar";
}

}  // namespace

std::vector<Query> parseQueries(const std::string& yamlText, const std::string& source,
                                const Problem& problem) {
  YAML::Node root;
  try {
    root = YAML::Load(yamlText);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ": not YAML (line " + std::to_string(e.mark.line + 1) + ": " + e.msg +
                     ")");
  }
  YAML::Node list = root;
  if (root.IsMap()) {
    list = root["queries"];
    if (!list) throw InputError(source + ": field 'queries' is missing");
  }
  if (!list.IsSequence() || list.size() == 0)
    throw InputError(source + ": field 'queries' must be a non-empty list of {start, goal}");
  const std::size_t dimension = problem.start.size();
  std::vector<Query> queries;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node entry = list[i];
    const std::string where = source + ": queries[" + std::to_string(i) + "]";
    if (!entry.IsMap()) throw InputError(where + " must be a map {name, start, goal}");
    for (const auto& key : entry) {
      const std::string k = key.first.as<std::string>();
      if (k != "name" && k != "start" && k != "goal")
        throw InputError(where + ": unknown field '" + k + "' (known: name, start, goal)");
    }
    Query q;
    q.name = "query " + std::to_string(i + 1);
    if (entry["name"]) {
      if (!entry["name"].IsScalar()) throw InputError(where + ": field 'name' must be a string");
      q.name = entry["name"].as<std::string>();
    }
    q.start = readState(entry, "start", where, dimension);
    q.goal = readState(entry, "goal", where, dimension);
    queries.push_back(std::move(q));
  }
  return queries;
}

std::vector<Query> readQueries(const std::string& path, const Problem& problem) {
  std::ifstream file(path);
  if (!file) throw InputError(path + ": cannot read the queries file");
  std::ostringstream text;
  text << file.rdbuf();
  return parseQueries(text.str(), path, problem);
}

std::vector<PlanResult> planQueries(const Problem& problem, const std::vector<Query>& queries,
                                    const PlanRequest& request, const QueriesOptions& options) {
  if (request.threads > 1)
    throw InputError("planQueries: threads must be 1 (queries run one after the other)");
  for (const Query& q : queries) checkSize(problem, q);
  Problem current = problem;  // shares the problem's spaces and checkers
  ompl::base::PlannerPtr planner;
  std::vector<PlanResult> results;
  results.reserve(queries.size());
  for (const Query& q : queries) {
    current.start = q.start;
    current.goal = q.goal;
    if (!options.reusePlanner || (!results.empty() && !keepsRoadmaps(results.front().planner)))
      planner.reset();
    results.push_back(detail::planWith(current, request, planner, request.cancel));
  }
  return results;
}

}  // namespace qmp::problem
