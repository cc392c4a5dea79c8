/// @file
/// @brief Several start and goal pairs in one world, planned one after the
/// other with one planner, so that QMP (and PRM) keep their roadmaps.
///
/// Each query is plan()'s pipeline (plan.h) with the query's start and goal:
/// checked, planned, certified and simplified within the request's time
/// limit, which applies to each query on its own.
#pragma once

#include <string>
#include <vector>

#include "qmp/problem/plan.h"
#include "qmp/problem/problem.h"

namespace qmp::problem {

/// One start and goal of the full robot, in the order of Problem::start
/// (Problem::coordinateNames).
struct Query {
  std::string name;  ///< "query N" (from 1) where a file names none
  std::vector<double> start, goal;
};

struct QueriesOptions {
  /// Keep one planner for all queries, clearQuery()'d between them: QMP,
  /// PRM and LazyPRM keep their roadmaps; the planners without multi-query
  /// support get a new planner per query (what OMPL's default clearQuery(),
  /// clear(), amounts to). false: a new planner per query for all, each
  /// seeded with the request's seed.
  bool reusePlanner{true};
};

/// The queries of a file: a YAML list of maps {name (optional), start,
/// goal}, or a map whose `queries` key is that list.
/// @throws InputError naming the file and field for a file that cannot be
/// read, a malformed entry, a value that is not a finite number, or a
/// start or goal whose length is not the problem's number of coordinates.
/// States out of bounds or in collision are accepted here; planQueries
/// reports them as the query's "invalid start" or "invalid goal".
std::vector<Query> readQueries(const std::string& path, const Problem& problem);
/// The same from YAML text; `source` names it in messages.
std::vector<Query> parseQueries(const std::string& yamlText, const std::string& source,
                                const Problem& problem);

/// Plans each query in turn, one result per query in order (a query whose
/// start or goal is invalid gets that status and the next one runs).
/// request.threads must be 1. With a seed, the results repeat for the same
/// problem, queries and request.
/// @throws InputError as plan() does, or for a query of the wrong size.
std::vector<PlanResult> planQueries(const Problem& problem, const std::vector<Query>& queries,
                                    const PlanRequest& request = {},
                                    const QueriesOptions& options = {});

}  // namespace qmp::problem
