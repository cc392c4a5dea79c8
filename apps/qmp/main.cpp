// qmp: plan or benchmark a problem from the command line.
//
//   qmp plan PROBLEM [--planner P] [--time-limit S] [--seed N] [--output FILE]
//                    [--quiet] [--param KEY=VALUE ...] [--no-simplify]
//                    [--package-path DIR ...]
//   qmp levels PROBLEM [--package-path DIR ...]
//   qmp bench PROBLEM [--planners P1,P2,...] [--runs N] [--time-limit S] [--seed N]
//                     [--log FILE.log] [--json FILE.json] [--db FILE.db]
//                     [--plot FILE.svg] [--simplify] [--quiet] [--param KEY=VALUE ...]
//   qmp bench PROBLEM... [--shard K/N] [--planner-param PLANNER:KEY=VALUE ...] (as above)
//   qmp merge LOG... [--log FILE.log] [--json FILE.json] [--db FILE.db] [--plot FILE.svg]
//   qmp campaign FILE.yaml (--local | --slurm) [--jobs N] [--out DIR]
//   qmp view RESULT.json [-o view.html] [--problem PROBLEM]
//   qmp check PROBLEM PATH.json [--step METRES] [--package-path DIR ...]
//
// Exit codes: 0 solved and certified (bench: finished; check: valid), 1 not
// solved (check: invalid, naming the first failing segment),
// 2 bad arguments or bad input, 3 an internal error.
#include <cmath>
#include <exception>
#include <iostream>
#include <limits>
#include <string>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <CLI/CLI.hpp>

#include "commands.h"
#include "qmp/error.h"
#include "qmp/problem/limits.h"
#include "qmp/problem/planner_factory.h"
#include "qmp/version.h"
#include "view.h"

namespace {

constexpr int kBadInput = 2;
constexpr int kInternalError = 3;

std::string plannerList() {
  std::string list;
  for (const std::string& name : qmp::problem::plannerNames())
    list += (list.empty() ? "" : ", ") + name;
  return list;
}

/// Plain-worded checks: CLI11's PositiveNumber prints the range of a double.
/// Whole numbers from `min` to 2^32 - 1.
CLI::Validator wholeNumber(unsigned long long min, const std::string& description) {
  return CLI::Validator(
      [min](std::string& value) -> std::string {
        constexpr unsigned long long kMax = std::numeric_limits<unsigned>::max();
        const bool digits = !value.empty() && value.size() <= 10 &&
                            value.find_first_not_of("0123456789") == std::string::npos;
        if (digits) {
          const unsigned long long n = std::stoull(value);
          if (n >= min && n <= kMax) return {};
        }
        return "must be an integer from " + std::to_string(min) + " to " + std::to_string(kMax) +
               ", got '" + value + "'";
      },
      description);
}

const CLI::Validator kPositiveInteger = wholeNumber(1, "POSITIVE INTEGER");
const CLI::Validator kSeedValue = wholeNumber(0, "SEED");

const CLI::Validator kPositiveSeconds(
    [](std::string& value) -> std::string {
      try {
        std::size_t used = 0;
        const double seconds = std::stod(value, &used);
        if (used == value.size() && seconds > 0.0 && seconds <= qmp::problem::kMaxTimeLimit)
          return {};
      } catch (const std::exception&) {
      }
      return "must be a positive number of seconds, at most 1e7, got '" + value + "'";
    },
    "SECONDS");

CLI::Option* addSeed(CLI::App& cmd, unsigned& seed) {
  return cmd
      .add_option("--seed", seed,
                  "Seed of OMPL's random numbers, 0 to 4294967295, for reproducible runs "
                  "(default: random)")
      ->check(kSeedValue);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"qmp: the Quotient-space roadMap Planner (Orthey, Escande, Yoshida, IROS 2018)"};
  app.require_subcommand(1);
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose, "Show OMPL's informational messages");
  app.set_version_flag("--version", std::string("qmp ") + qmp::kVersion);

  const std::string problemHelp =
      "A builtin problem: builtin:hypercube-N (3 <= N <= 300; levels R2 < R3 < ... < RN), "
      "builtin:hypercube-N-step-S (levels R2 < R(2+S) < ... < RN), builtin:planar-arm, "
      "builtin:nonsimple, builtin:spurious, builtin:double-l";

  qmp::cli::PlanArgs plan;
  unsigned planSeed = 0;
  CLI::App* planCmd = app.add_subcommand("plan", "Plan one path and write it as JSON");
  planCmd->add_option("PROBLEM", plan.problem, problemHelp)->required();
  std::string planPlanner;
  double planTimeLimit = 0.0;
  CLI::Option* planPlannerOpt =
      planCmd->add_option("--planner", planPlanner,
                          "One of: " + plannerList() + " (default: the problem file's, else qmp)");
  CLI::Option* planTimeOpt =
      planCmd
          ->add_option("--time-limit", planTimeLimit,
                       "Planning time limit, seconds (default: the problem file's, else 10)")
          ->check(kPositiveSeconds);
  CLI::Option* planSeedOpt = addSeed(*planCmd, planSeed);
  planCmd->add_option("--output", plan.output, "Where to write the path as JSON")
      ->capture_default_str();
  planCmd->add_flag("--quiet", plan.quiet, "No progress, notes or OMPL warnings on stderr");
  planCmd->add_flag("--roadmap", plan.roadmap,
                    "Add each level's roadmap to the JSON (for qmp view)");
  planCmd->add_option("--view", plan.view, "Also write a self-contained HTML viewer here");
  planCmd->add_option("--param", plan.params,
                      "Planner parameter KEY=VALUE (OMPL ParamSet), repeatable");
  bool planNoSimplify = false;
  planCmd->add_flag("--no-simplify", planNoSimplify,
                    "Keep the raw certified path (default: shorten it with OMPL's "
                    "PathSimplifier and certify it again)");
  planCmd
      ->add_option("--package-path", plan.packagePath,
                   "A folder searched for package:// URIs, repeatable")
      ->check(CLI::ExistingDirectory);
  planCmd->add_option("--queries", plan.queries,
                      "A YAML list of {name, start, goal} in the problem's coordinate order: "
                      "plan each with one planner (QMP keeps its roadmaps); --time-limit is "
                      "per query");
  planCmd->add_flag("--fresh-planner", plan.freshPlanner,
                    "With --queries: a new planner per query (for comparison)");
  planCmd
      ->add_option("--threads", plan.threads,
                   "Race N planners seeded seed, seed+1, ... on copies of the problem; the "
                   "first certified path wins (not reproducible byte for byte)")
      ->check(CLI::Range(1u, 64u))
      ->capture_default_str();

  qmp::cli::LevelsArgs levels;
  CLI::App* levelsCmd = app.add_subcommand(
      "levels", "Print a problem's levels, their spaces and the nesting check, without planning");
  levelsCmd->add_option("PROBLEM", levels.problem, problemHelp + ", or a problem file")->required();
  levelsCmd
      ->add_option("--package-path", levels.packagePath,
                   "A folder searched for package:// URIs, repeatable")
      ->check(CLI::ExistingDirectory);

  qmp::cli::BenchArgs bench;
  unsigned benchSeed = 0;
  CLI::App* benchCmd =
      app.add_subcommand("bench", "Run planners repeatedly and compare (OMPL benchmark log)");
  benchCmd
      ->add_option("PROBLEM", bench.problems,
                   problemHelp +
                       ", or a problem file; several make (problem, planner, run) "
                       "triples, problems first")
      ->required();
  benchCmd->add_option("--planners", bench.planners, "Comma-separated, of: " + plannerList())
      ->delimiter(',')
      ->capture_default_str();
  benchCmd->add_option("--runs", bench.runs, "Runs per planner")
      ->check(kPositiveInteger)
      ->capture_default_str();
  benchCmd->add_option("--time-limit", bench.timeLimit, "Time limit per run, seconds")
      ->check(kPositiveSeconds)
      ->capture_default_str();
  CLI::Option* benchSeedOpt = addSeed(*benchCmd, benchSeed);
  benchCmd->add_option("--log", bench.log, "OMPL benchmark log ('' to skip)")
      ->capture_default_str();
  benchCmd->add_option("--json", bench.json, "JSON summary ('' to skip)")->capture_default_str();
  benchCmd->add_option("--db", bench.db,
                       "Planner Arena SQLite database, converted from the log by "
                       "ompl_benchmark_statistics (Debian package ompl-demos); an existing file "
                       "is removed first (default: the log path with extension .db; '' to skip)");
  benchCmd->add_option("--plot", bench.plot,
                       "SVG box plot of the run times per planner, unsolved runs at the time "
                       "limit (default: the log path with extension .svg; '' to skip)");
  benchCmd->add_flag("--simplify", bench.simplify, "Simplify solved paths before measuring");
  benchCmd->add_flag("--quiet", bench.quiet, "No progress on stderr");
  benchCmd->add_option("--param", bench.params,
                       "QMP parameter KEY=VALUE (qmp and qmpstar), repeatable");
  benchCmd->add_option("--planner-param", bench.plannerParams,
                       "Parameter of any planner, PLANNER:KEY=VALUE, repeatable");
  benchCmd->add_option("--shard", bench.shard,
                       "K/N: run only the triples i (in problem, planner, run order) with "
                       "i % N == K, K from 0 to N-1; needs --seed. With several problems, "
                       "--log FILE.log writes FILE.<i>.log for problem i");

  qmp::cli::MergeArgs merge;
  CLI::App* mergeCmd = app.add_subcommand(
      "merge", "Merge the OMPL logs of 'qmp bench --shard' runs into one set of outputs");
  mergeCmd->add_option("LOG", merge.logs, "The shards' logs, every problem's")->required();
  mergeCmd
      ->add_option("--log", merge.log, "The merged OMPL log (FILE.<i>.log per problem for several)")
      ->capture_default_str();
  mergeCmd->add_option("--json", merge.json, "JSON summary ('' to skip)")->capture_default_str();
  mergeCmd->add_option("--db", merge.db,
                       "Planner Arena database (default: the log path with extension .db; '' to "
                       "skip)");
  mergeCmd->add_option("--plot", merge.plot,
                       "SVG box plot (default: the log path with extension .svg; '' to skip)");
  mergeCmd->add_flag("--quiet", merge.quiet, "No messages on stderr");

  qmp::cli::CampaignArgs campaign;
  CLI::App* campaignCmd = app.add_subcommand(
      "campaign", "Run a campaign file (docs/campaigns.md) as shards here, or write Slurm jobs");
  campaignCmd->add_option("FILE", campaign.file, "The campaign file (YAML)")->required();
  campaignCmd->add_flag("--local", campaign.local,
                        "Run the shards here, as --jobs worker processes, then merge them");
  campaignCmd->add_flag("--slurm", campaign.slurm,
                        "Write a job-array script (one shard per task), a merge job and "
                        "submit.sh into --out");
  campaignCmd->add_option("--jobs", campaign.jobs, "The number of shards")
      ->check(kPositiveInteger)
      ->capture_default_str();
  campaignCmd->add_option("--out", campaign.out,
                          "Output folder (default: <campaign name>-results)");
  campaignCmd->add_flag("--quiet", campaign.quiet, "No messages on stderr");

  std::string viewResult, viewOut{"view.html"}, viewProblem;
  CLI::App* viewCmd = app.add_subcommand("view", "Write a self-contained HTML viewer of a plan");
  viewCmd->add_option("RESULT", viewResult, "The JSON written by 'qmp plan'")->required();
  viewCmd->add_option("-o,--output", viewOut, "The HTML file to write")->capture_default_str();
  viewCmd->add_option("--problem", viewProblem, "The problem file, if not the one RESULT names");

  qmp::cli::CheckArgs check;
  double checkStep = 0.0;
  CLI::App* checkCmd = app.add_subcommand(
      "check", "Re-check a saved path: start, goal, bounds, and every segment at a fine step");
  checkCmd->add_option("PROBLEM", check.problem, problemHelp + ", or a problem file")->required();
  checkCmd->add_option("PATH", check.path, "The JSON written by 'qmp plan'")->required();
  CLI::Option* checkStepOpt =
      checkCmd
          ->add_option("--step", checkStep,
                       "Largest robot-point displacement between checked states, metres "
                       "(default: the problem's certification step)")
          ->check(CLI::PositiveNumber);
  checkCmd
      ->add_option("--package-path", check.packagePath,
                   "A folder searched for package:// URIs, repeatable")
      ->check(CLI::ExistingDirectory);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::cerr << "qmp: error: " << e.what() << " (run 'qmp --help')" << std::endl;
    return kBadInput;
  }

  // --quiet keeps OMPL's warnings (QMP's re-check of a segment, say) off
  // stderr too; -v wins over it.
  const bool quiet = (planCmd->parsed() && plan.quiet) || (benchCmd->parsed() && bench.quiet);
  ompl::msg::setLogLevel(verbose ? ompl::msg::LOG_INFO
                                 : (quiet ? ompl::msg::LOG_ERROR : ompl::msg::LOG_WARN));
  // Before the problem is built: RNGs created earlier would not follow it.
  plan.simplify = !planNoSimplify;
  if (planPlannerOpt->count() > 0) plan.planner = planPlanner;
  if (planTimeOpt->count() > 0) plan.timeLimit = planTimeLimit;
  if (planCmd->parsed() && planSeedOpt->count() > 0) {
    plan.seed = planSeed;
    ompl::RNG::setSeed(qmp::problem::omplSeed(planSeed));
  }
  if (benchCmd->parsed() && benchSeedOpt->count() > 0) {
    bench.seed = benchSeed;
    ompl::RNG::setSeed(qmp::problem::omplSeed(benchSeed));
  }

  if (checkStepOpt->count() > 0) check.step = checkStep;

  try {
    if (checkCmd->parsed()) return qmp::cli::runCheck(check);
    if (viewCmd->parsed()) return qmp::cli::runView(viewResult, viewOut, viewProblem);
    if (levelsCmd->parsed()) return qmp::cli::runLevels(levels);
    if (mergeCmd->parsed()) return qmp::cli::runMerge(merge);
    if (campaignCmd->parsed()) return qmp::cli::runCampaign(campaign);
    return planCmd->parsed() ? qmp::cli::runPlan(plan) : qmp::cli::runBench(bench);
  } catch (const qmp::InputError& e) {
    std::cerr << "qmp: error: " << e.what() << std::endl;
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "qmp: internal error: " << e.what() << std::endl;
    return kInternalError;
  }
}
