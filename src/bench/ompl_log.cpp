#include "qmp/bench/ompl_log.h"

#include <fstream>
#include <istream>
#include <ostream>
#include <set>
#include <sstream>

#include "qmp/error.h"

namespace qmp::bench {

namespace {

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// Reads a log line by line, keeping the line number for messages.
class LineReader {
 public:
  LineReader(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {}

  /// The next line without consuming it; false at the end.
  bool peek(std::string& line) {
    if (!havePeeked_) {
      havePeeked_ = static_cast<bool>(std::getline(in_, peeked_));
      if (havePeeked_ && !peeked_.empty() && peeked_.back() == '\r') peeked_.pop_back();
      peekedValid_ = havePeeked_;
      havePeeked_ = true;
    }
    line = peeked_;
    return peekedValid_;
  }

  std::string next(const std::string& what) {
    std::string line;
    if (!peek(line)) fail("ended where " + what + " was expected");
    havePeeked_ = false;
    ++number_;
    return line;
  }

  /// "N suffix" -> N, e.g. "3 planners".
  std::size_t count(const std::string& suffix) {
    const std::string line = next("'N " + suffix + "'");
    return parseCount(line, suffix);
  }

  std::size_t parseCount(const std::string& line, const std::string& suffix) {
    const std::string what = "'N " + suffix + "'";
    if (!endsWith(line, " " + suffix)) fail("expected " + what + ", got '" + line + "'");
    const std::string n = line.substr(0, line.size() - suffix.size() - 1);
    if (n.empty() || n.size() > 9 || n.find_first_not_of("0123456789") != std::string::npos)
      fail("expected " + what + ", got '" + line + "'");
    return std::stoul(n);
  }

  /// "VALUE suffix" -> VALUE as a double.
  double number(const std::string& suffix) {
    const std::string line = next("'X " + suffix + "'");
    return parseNumber(line, suffix);
  }

  double parseNumber(const std::string& line, const std::string& suffix) {
    if (!endsWith(line, " " + suffix)) fail("expected 'X " + suffix + "', got '" + line + "'");
    const std::string v = line.substr(0, line.size() - suffix.size() - 1);
    try {
      std::size_t used = 0;
      const double x = std::stod(v, &used);
      if (used == v.size()) return x;
    } catch (const std::exception&) {
    }
    fail("expected a number before '" + suffix + "', got '" + line + "'");
  }

  /// "N suffix" -> N, up to 2^64 - 1.
  std::uint64_t integer(const std::string& suffix) {
    const std::string line = next("'N " + suffix + "'");
    if (!endsWith(line, " " + suffix)) fail("expected 'N " + suffix + "', got '" + line + "'");
    const std::string n = line.substr(0, line.size() - suffix.size() - 1);
    if (n.empty() || n.size() > 19 || n.find_first_not_of("0123456789") != std::string::npos)
      fail("expected an integer before '" + suffix + "', got '" + line + "'");
    return std::stoull(n);
  }

  std::string block(const std::string& what) {
    const std::string open = next("'<<<|' opening " + what);
    if (open != "<<<|") fail("expected '<<<|' opening " + what + ", got '" + open + "'");
    std::string text;
    for (;;) {
      const std::string line = next("'|>>>' closing " + what);
      if (startsWith(line, "|>>>")) return text;
      text += line + '\n';
    }
  }

  [[noreturn]] void fail(const std::string& why) const {
    throw InputError(source_ + ": line " + std::to_string(number_ + 1) + ": " + why);
  }

 private:
  std::istream& in_;
  std::string source_;
  std::string peeked_;
  bool havePeeked_{false};
  bool peekedValid_{false};
  std::size_t number_{0};
};

/// "name TYPE = value" or "key = value".
std::pair<std::string, std::string> keyValue(LineReader& reader, const std::string& what) {
  const std::string line = reader.next(what);
  const auto eq = line.find(" = ");
  if (eq == std::string::npos)
    reader.fail("expected " + what + " 'KEY = VALUE', got '" + line + "'");
  return {line.substr(0, eq), line.substr(eq + 3)};
}

void readPlanner(LineReader& reader, LogPlanner& p) {
  p.name = reader.next("a planner's name");
  const std::size_t common = reader.count("common properties");
  for (std::size_t i = 0; i < common; ++i) p.common.insert(keyValue(reader, "a common property"));
  const std::size_t props = reader.count("properties for each run");
  std::vector<std::string> names;
  for (std::size_t i = 0; i < props; ++i) {
    names.push_back(reader.next("a run property's name"));
    if (names.back().find(' ') == std::string::npos)
      reader.fail("expected a run property 'NAME TYPE', got '" + names.back() + "'");
  }
  const std::size_t runs = reader.count("runs");
  for (std::size_t r = 0; r < runs; ++r) {
    const std::string line = reader.next("a run's values");
    std::map<std::string, std::string> run;
    std::size_t begin = 0;
    for (std::size_t k = 0; k < names.size(); ++k) {
      const auto end = line.find("; ", begin);
      if (end == std::string::npos)
        reader.fail("a run has fewer than the " + std::to_string(names.size()) + " values");
      if (end > begin) run[names[k]] = line.substr(begin, end - begin);
      begin = end + 2;
    }
    if (begin != line.size())
      reader.fail("a run has more than the " + std::to_string(names.size()) + " values");
    p.runs.push_back(std::move(run));
  }
  const std::string line = reader.next("'.' or the progress properties");
  if (line == ".") return;
  p.hasProgress = true;
  const std::size_t progressProps = reader.parseCount(line, "progress properties for each run");
  for (std::size_t i = 0; i < progressProps; ++i)
    p.progressNames.push_back(reader.next("a progress property's name"));
  const std::size_t progressRuns = reader.count("runs");
  for (std::size_t r = 0; r < progressRuns; ++r) p.progress.push_back(reader.next("progress data"));
  const std::string dot = reader.next("'.' ending a planner");
  if (dot != ".") reader.fail("expected '.' ending planner " + p.name + ", got '" + dot + "'");
}

}  // namespace

bool writeLog(std::ostream& out, const LogExperiment& exp) {
  out << "OMPL version " << exp.version << '\n';
  out << "Experiment " << (exp.name.empty() ? "NO_NAME" : exp.name) << '\n';
  out << exp.properties.size() << " experiment properties\n";
  for (const auto& [key, value] : exp.properties) out << key << " = " << value << '\n';
  out << "Running on " << (exp.host.empty() ? "UNKNOWN" : exp.host) << '\n';
  out << "Starting at " << exp.startTime << '\n';
  out << "<<<|\n" << exp.setupInfo << "|>>>\n";
  out << "<<<|\n" << exp.cpuInfo << "|>>>\n";
  out << exp.seed << " is the random seed\n";
  out << exp.timeLimit << " seconds per run\n";
  out << exp.memoryLimit << " MB per run\n";
  out << exp.runCount << " runs per planner\n";
  out << exp.totalDuration << " seconds spent to collect the data\n";
  out << exp.enums.size() << (exp.enums.size() == 1 ? " enum type\n" : " enum types\n");
  for (const std::string& e : exp.enums) out << e << '\n';
  out << exp.planners.size() << " planners\n";
  for (const LogPlanner& p : exp.planners) {
    out << p.name << '\n';
    out << p.common.size() << " common properties\n";
    for (const auto& [key, value] : p.common) out << key << " = " << value << '\n';
    std::set<std::string> names;
    for (const auto& run : p.runs)
      for (const auto& [key, value] : run) names.insert(key);
    out << names.size() << " properties for each run\n";
    for (const std::string& n : names) out << n << '\n';
    out << p.runs.size() << " runs\n";
    for (const auto& run : p.runs) {
      for (const std::string& n : names) {
        const auto it = run.find(n);
        if (it != run.end()) out << it->second;
        out << "; ";
      }
      out << '\n';
    }
    if (p.hasProgress) {
      out << p.progressNames.size() << " progress properties for each run\n";
      for (const std::string& n : p.progressNames) out << n << '\n';
      out << p.progress.size() << " runs\n";
      for (const std::string& line : p.progress) out << line << '\n';
    }
    out << ".\n";
  }
  return static_cast<bool>(out);
}

LogExperiment readLog(std::istream& in, const std::string& source) {
  LineReader reader(in, source);
  LogExperiment exp;
  std::string line;
  if (reader.peek(line) && !startsWith(line, "Experiment ")) {
    line = reader.next("the version");
    const auto at = line.find(" version");
    if (at == std::string::npos) reader.fail("expected 'OMPL version ...', got '" + line + "'");
    exp.version = line.size() > at + 9 ? line.substr(at + 9) : "";
  }
  line = reader.next("'Experiment NAME'");
  if (!startsWith(line, "Experiment "))
    reader.fail("expected 'Experiment NAME', got '" + line + "'");
  exp.name = line.substr(11);
  if (reader.peek(line) && endsWith(line, " experiment properties")) {
    const std::size_t n = reader.count("experiment properties");
    for (std::size_t i = 0; i < n; ++i)
      exp.properties.insert(keyValue(reader, "an experiment property"));
  }
  line = reader.next("'Running on HOST'");
  if (!startsWith(line, "Running on "))
    reader.fail("expected 'Running on HOST', got '" + line + "'");
  exp.host = line.substr(11);
  line = reader.next("'Starting at DATE'");
  if (!startsWith(line, "Starting at "))
    reader.fail("expected 'Starting at DATE', got '" + line + "'");
  exp.startTime = line.substr(12);
  exp.setupInfo = reader.block("the setup");
  if (reader.peek(line) && line == "<<<|") exp.cpuInfo = reader.block("the CPU information");
  exp.seed = reader.integer("is the random seed");
  exp.timeLimit = reader.number("seconds per run");
  exp.memoryLimit = reader.number("MB per run");
  if (reader.peek(line) && endsWith(line, " runs per planner"))
    exp.runCount = static_cast<unsigned>(reader.count("runs per planner"));
  exp.totalDuration = reader.number("seconds spent to collect the data");
  if (reader.peek(line) && (endsWith(line, " enum type") || endsWith(line, " enum types"))) {
    const std::size_t n = reader.count(endsWith(line, " enum type") ? "enum type" : "enum types");
    for (std::size_t i = 0; i < n; ++i) exp.enums.push_back(reader.next("an enum"));
  }
  const std::size_t planners = reader.count("planners");
  exp.planners.resize(planners);
  for (LogPlanner& p : exp.planners) readPlanner(reader, p);
  return exp;
}

LogExperiment readLogFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the benchmark log");
  return readLog(in, path);
}

}  // namespace qmp::bench

namespace qmp::bench {

std::string numberedPath(const std::string& path, std::size_t index, std::size_t count) {
  if (count == 1 || path.empty()) return path;
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  const bool hasExtension =
      dot != std::string::npos && dot > 0 && (slash == std::string::npos || dot > slash + 1);
  const std::string stem = hasExtension ? path.substr(0, dot) : path;
  const std::string extension = hasExtension ? path.substr(dot) : "";
  return stem + "." + std::to_string(index) + extension;
}

}  // namespace qmp::bench
