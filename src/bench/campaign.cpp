#include "qmp/bench/campaign.h"

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "qmp/bench/ompl_log.h"
#include "qmp/error.h"
#include "qmp/problem/builtin.h"

namespace qmp::bench {

namespace fs = std::filesystem;

namespace {

const char* const kTaskVariable = "${SLURM_ARRAY_TASK_ID}";

/// Reads one campaign file, naming it and the field in every error.
class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& why) const {
    throw InputError(path_ + ": " + field + ": " + why);
  }

  std::string scalar(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(field, "expected a single value");
    return node.Scalar();
  }

  unsigned positive(const YAML::Node& node, const std::string& field) const {
    const std::string v = scalar(node, field);
    if (v.empty() || v.size() > 9 || v.find_first_not_of("0123456789") != std::string::npos ||
        std::stoul(v) == 0)
      fail(field, "expected a positive integer, got '" + v + "'");
    return static_cast<unsigned>(std::stoul(v));
  }

  double seconds(const YAML::Node& node, const std::string& field) const {
    const std::string v = scalar(node, field);
    try {
      std::size_t used = 0;
      const double x = std::stod(v, &used);
      if (used == v.size() && x > 0.0 && std::isfinite(x)) return x;
    } catch (const std::exception&) {
    }
    fail(field, "expected a positive number of seconds, got '" + v + "'");
  }

  bool boolean(const YAML::Node& node, const std::string& field) const {
    const std::string v = scalar(node, field);
    if (v == "true" || v == "yes" || v == "on") return true;
    if (v == "false" || v == "no" || v == "off") return false;
    fail(field, "expected true or false, got '" + v + "'");
  }

  std::vector<std::string> list(const YAML::Node& node, const std::string& field) const {
    if (!node.IsSequence()) fail(field, "expected a list");
    std::vector<std::string> items;
    for (std::size_t i = 0; i < node.size(); ++i)
      items.push_back(scalar(node[i], field + "[" + std::to_string(i) + "]"));
    return items;
  }

  void onlyKeys(const YAML::Node& node, const std::string& field,
                const std::set<std::string>& known) const {
    if (!node.IsMap()) fail(field.empty() ? "top level" : field, "expected a mapping");
    for (const auto& entry : node) {
      const std::string key = entry.first.Scalar();
      if (!known.count(key)) {
        std::string list;
        for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
        fail(field.empty() ? key : field + "." + key, "unknown key (known: " + list + ")");
      }
    }
  }

 private:
  std::string path_;
};

void readSlurm(const Reader& reader, const YAML::Node& node, SlurmSettings& slurm) {
  reader.onlyKeys(node, "slurm", {"partition", "account", "mem", "time", "extra"});
  if (node["partition"]) slurm.partition = reader.scalar(node["partition"], "slurm.partition");
  if (node["account"]) slurm.account = reader.scalar(node["account"], "slurm.account");
  if (node["mem"]) slurm.mem = reader.scalar(node["mem"], "slurm.mem");
  if (node["time"]) slurm.time = reader.scalar(node["time"], "slurm.time");
  if (node["extra"]) {
    slurm.extra = reader.list(node["extra"], "slurm.extra");
    for (const std::string& option : slurm.extra)
      if (option.rfind("--", 0) != 0 || option.find('\n') != std::string::npos)
        reader.fail("slurm.extra",
                    "expected sbatch options such as '--qos=long', got '" + option + "'");
  }
  for (const std::string* value : {&slurm.partition, &slurm.account, &slurm.mem, &slurm.time})
    if (value->find_first_of(" \t\n'\"$`\\") != std::string::npos)
      reader.fail("slurm", "'" + *value + "' has a space or shell character");
}

}  // namespace

Campaign loadCampaign(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path + ": cannot read the campaign file");
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  const Reader reader(path);
  reader.onlyKeys(root, "",
                  {"name", "problems", "planners", "runs", "time_limit", "seed", "simplify",
                   "params", "slurm"});
  for (const char* key : {"problems", "planners", "runs", "time_limit", "seed"})
    if (!root[key]) reader.fail(key, "missing (required)");

  Campaign c;
  c.path = path;
  c.name = root["name"] ? reader.scalar(root["name"], "name") : fs::path(path).stem().string();
  if (c.name.empty() || c.name.find_first_of(" \t\n/'\"$`\\") != std::string::npos)
    reader.fail("name", "'" + c.name + "' is empty or has a space, '/' or a shell character");
  const fs::path folder = fs::absolute(fs::path(path)).parent_path();
  std::set<std::string> seen;
  for (const std::string& problem : reader.list(root["problems"], "problems")) {
    std::string resolved = problem;
    if (!problem::isBuiltinName(problem)) {
      const fs::path p(problem);
      resolved = (p.is_absolute() ? p : folder / p).lexically_normal().string();
      if (!fs::is_regular_file(resolved))
        reader.fail("problems", "no problem file '" + resolved + "'");
    }
    if (!seen.insert(resolved).second) reader.fail("problems", "'" + problem + "' is listed twice");
    c.problems.push_back(resolved);
  }
  if (c.problems.empty()) reader.fail("problems", "the list is empty");
  c.planners = reader.list(root["planners"], "planners");
  if (c.planners.empty()) reader.fail("planners", "the list is empty");
  std::set<std::string> planners(c.planners.begin(), c.planners.end());
  if (planners.size() != c.planners.size()) reader.fail("planners", "a planner is listed twice");
  c.runs = reader.positive(root["runs"], "runs");
  c.timeLimit = reader.seconds(root["time_limit"], "time_limit");
  c.seed = reader.positive(root["seed"], "seed");
  if (root["simplify"]) c.simplify = reader.boolean(root["simplify"], "simplify");
  if (root["params"]) {
    const YAML::Node params = root["params"];
    reader.onlyKeys(params, "params", planners);
    for (const auto& entry : params) {
      const std::string planner = entry.first.Scalar();
      const std::string field = "params." + planner;
      if (!entry.second.IsMap()) reader.fail(field, "expected a mapping of parameters");
      for (const auto& kv : entry.second) {
        const std::string key = kv.first.Scalar();
        const std::string value = reader.scalar(kv.second, field + "." + key);
        if (key.empty() || key.find_first_of("=: \t\n") != std::string::npos)
          reader.fail(field + "." + key, "a parameter name has no '=', ':' or space");
        c.params[planner][key] = value;
      }
    }
  }
  if (root["slurm"]) readSlurm(reader, root["slurm"], c.slurm);
  return c;
}

std::string CampaignLayout::shardLog(const std::string& shard) const {
  return outDir + "/shards/shard-" + shard + ".log";
}
std::string CampaignLayout::shardJson(const std::string& shard) const {
  return outDir + "/shards/shard-" + shard + ".json";
}
std::string CampaignLayout::shardOutput(const std::string& shard) const {
  return outDir + "/logs/shard-" + shard + ".out";
}
std::string CampaignLayout::mergedLog() const { return outDir + "/campaign.log"; }
std::string CampaignLayout::mergedDb() const { return outDir + "/campaign.db"; }
std::string CampaignLayout::mergedJson() const { return outDir + "/campaign.json"; }
std::string CampaignLayout::mergedPlot() const { return outDir + "/campaign.svg"; }

std::vector<std::string> shardArguments(const Campaign& campaign, const std::string& shard,
                                        unsigned shards, const CampaignLayout& layout) {
  std::vector<std::string> args{"bench"};
  args.insert(args.end(), campaign.problems.begin(), campaign.problems.end());
  std::string planners;
  for (const std::string& p : campaign.planners) planners += (planners.empty() ? "" : ",") + p;
  std::ostringstream limit;
  limit.precision(17);
  limit << campaign.timeLimit;
  args.insert(args.end(),
              {"--planners", planners, "--runs", std::to_string(campaign.runs), "--time-limit",
               limit.str(), "--seed", std::to_string(campaign.seed), "--shard",
               shard + "/" + std::to_string(shards), "--log", layout.shardLog(shard), "--json",
               layout.shardJson(shard), "--db", "", "--plot", "", "--quiet"});
  if (campaign.simplify) args.emplace_back("--simplify");
  for (const auto& [planner, params] : campaign.params)
    for (const auto& [key, value] : params)
      args.insert(args.end(), {"--planner-param", planner + ":" + key + "=" + value});
  return args;
}

std::vector<std::string> mergeArguments(const Campaign& campaign, unsigned shards,
                                        const CampaignLayout& layout) {
  std::vector<std::string> args{"merge"};
  const std::size_t problems = campaign.problems.size();
  for (unsigned k = 0; k < shards; ++k)
    for (std::size_t p = 0; p < problems; ++p)
      args.push_back(numberedPath(layout.shardLog(std::to_string(k)), p, problems));
  args.insert(args.end(), {"--log", layout.mergedLog(), "--json", layout.mergedJson(), "--db",
                           layout.mergedDb(), "--plot", layout.mergedPlot()});
  return args;
}

std::string shardTime(const Campaign& campaign, unsigned shards) {
  const std::size_t runs = (campaign.triples() + shards - 1) / shards;
  const double seconds = runs * (1.25 * campaign.timeLimit + 5.0) + 300.0;
  const auto minutes = static_cast<unsigned long>(std::ceil(seconds / 60.0));
  const unsigned long days = minutes / (24 * 60), hours = minutes / 60 % 24, mins = minutes % 60;
  char text[32];
  std::snprintf(text, sizeof text, "%lu-%02lu:%02lu:00", days, hours, mins);
  return text;
}

std::string shellQuote(const std::string& word) {
  const auto plain = [](const std::string& s) {
    return !s.empty() && s.find_first_not_of(
                             "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                             "0123456789_./:=,+-@%") == std::string::npos;
  };
  const auto quote = [&plain](const std::string& s) {
    if (plain(s)) return s;
    std::string q = "'";
    for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
  };
  std::string out;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t at = word.find(kTaskVariable, begin);
    const std::string piece =
        word.substr(begin, at == std::string::npos ? std::string::npos : at - begin);
    if (!piece.empty() || (at == std::string::npos && out.empty())) out += quote(piece);
    if (at == std::string::npos) return out;
    out += std::string("\"") + kTaskVariable + "\"";
    begin = at + std::string(kTaskVariable).size();
  }
}

namespace {

std::string commandLine(const std::string& program, const std::vector<std::string>& args) {
  std::string line = shellQuote(program);
  for (const std::string& a : args) line += " \\\n  " + shellQuote(a);
  return line;
}

void resources(std::ostringstream& s, const SlurmSettings& slurm) {
  if (!slurm.partition.empty()) s << "#SBATCH --partition=" << slurm.partition << '\n';
  if (!slurm.account.empty()) s << "#SBATCH --account=" << slurm.account << '\n';
  if (!slurm.mem.empty()) s << "#SBATCH --mem=" << slurm.mem << '\n';
  for (const std::string& option : slurm.extra) s << "#SBATCH " << option << '\n';
}

}  // namespace

SlurmScripts slurmScripts(const Campaign& campaign, unsigned shards, const std::string& qmp,
                          const CampaignLayout& layout) {
  SlurmScripts scripts;
  std::ostringstream array;
  array << "#!/bin/bash\n"
        << "# " << campaign.name << ": " << campaign.problems.size() << " problems x "
        << campaign.planners.size() << " planners x " << campaign.runs << " runs of "
        << campaign.timeLimit << " s, as " << shards << " shards of `qmp bench`.\n"
        << "# Written by `qmp campaign " << campaign.path << " --slurm`; submit with submit.sh.\n"
        << "#SBATCH --job-name=qmp-" << campaign.name << '\n'
        << "#SBATCH --array=0-" << shards - 1 << '\n'
        << "#SBATCH --ntasks=1\n"
        << "#SBATCH --cpus-per-task=1\n"
        << "#SBATCH --time="
        << (campaign.slurm.time.empty() ? shardTime(campaign, shards) : campaign.slurm.time) << '\n'
        << "#SBATCH --output=" << layout.outDir << "/logs/shard-%a.out\n";
  resources(array, campaign.slurm);
  array << "set -euo pipefail\n"
        << "exec " << commandLine(qmp, shardArguments(campaign, kTaskVariable, shards, layout))
        << '\n';
  scripts.array = array.str();

  std::ostringstream merge;
  merge << "#!/bin/bash\n"
        << "# Merges the shards of " << campaign.name
        << " into one Planner Arena database, JSON summary and box plot.\n"
        << "#SBATCH --job-name=qmp-" << campaign.name << "-merge\n"
        << "#SBATCH --ntasks=1\n"
        << "#SBATCH --cpus-per-task=1\n"
        << "#SBATCH --time=0-00:30:00\n"
        << "#SBATCH --output=" << layout.outDir << "/logs/merge.out\n";
  resources(merge, campaign.slurm);
  merge << "set -euo pipefail\n"
        << "exec " << commandLine(qmp, mergeArguments(campaign, shards, layout)) << '\n';
  scripts.merge = merge.str();

  std::ostringstream submit;
  submit << "#!/bin/bash\n"
         << "# Submits the job array, then the merge, which starts when every shard\n"
         << "# succeeded (afterok). Prints the two job ids.\n"
         << "set -euo pipefail\n"
         << "cd " << shellQuote(layout.outDir) << '\n'
         << "array=$(sbatch --parsable campaign.sbatch)\n"
         << "array=${array%%;*}\n"
         << "merge=$(sbatch --parsable --dependency=afterok:\"$array\" merge.sbatch)\n"
         << "merge=${merge%%;*}\n"
         << "echo \"$array $merge\"\n";
  scripts.submit = submit.str();
  return scripts;
}

}  // namespace qmp::bench
