#include "qmp/bench/planner_arena.h"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include "qmp/bench/benchmark.h"
#include "qmp/error.h"
#include "qmp/problem/builtin.h"

namespace fs = std::filesystem;
namespace qb = qmp::bench;

namespace {

class PlannerArena : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("qmp_arena_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  /// An executable shell script standing in for the tool.
  std::string script(const std::string& name, const std::string& body) const {
    const std::string file = path(name);
    std::ofstream(file) << "#!/bin/sh\n" << body << '\n';
    ::chmod(file.c_str(), 0755);
    return file;
  }

  static std::string read(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  /// The message of the InputError that `f` throws, or "" when it throws none.
  template <typename F>
  static std::string inputError(F&& f) {
    try {
      f();
    } catch (const qmp::InputError& e) {
      return e.what();
    }
    return {};
  }

  fs::path dir_;
};

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_F(PlannerArena, FindsAnExecutableOnPathOrByItsPath) {
  EXPECT_FALSE(qb::findExecutable("sh").empty());
  EXPECT_EQ(qb::findExecutable("/bin/sh"), "/bin/sh");
  EXPECT_TRUE(qb::findExecutable("qmp-no-such-tool").empty());
  EXPECT_TRUE(qb::findExecutable(path("missing")).empty());
  std::ofstream(path("plain.txt")) << "not executable\n";
  EXPECT_TRUE(qb::findExecutable(path("plain.txt")).empty());
}

TEST_F(PlannerArena, AMissingToolIsAnInputErrorThatSaysToInstallOmplDemos) {
  const std::string db = path("out.db");
  const std::string message =
      inputError([&] { qb::writePlannerArenaDb(path("x.log"), db, "qmp-no-such-tool"); });
  EXPECT_TRUE(contains(message, "qmp-no-such-tool")) << message;
  EXPECT_TRUE(contains(message, db)) << message;
  EXPECT_TRUE(contains(message, "ompl-demos")) << message;
  EXPECT_TRUE(contains(message, "--db ''")) << message;
}

TEST_F(PlannerArena, PassesArgumentsUnquotedAndReportsAFailingToolsExitAndLastLine) {
  // A shell would split or choke on this name; a vector of arguments does not.
  const std::string db = path("it's a \"db\" $HOME.db");
  const std::string tool =
      script("fails.sh", "echo 'Processing'\necho \"cannot open [$1] [$2] [$3]\" >&2\nexit 3");
  const std::string message = inputError([&] { qb::writePlannerArenaDb("in.log", db, tool); });
  EXPECT_TRUE(contains(message, tool)) << message;
  EXPECT_TRUE(contains(message, "exit status 3")) << message;
  EXPECT_TRUE(contains(message, "cannot open [in.log] [-d] [" + db + "]")) << message;
}

TEST_F(PlannerArena, AToolThatSucceedsWithoutWritingTheDatabaseIsAnError) {
  const std::string db = path("out.db");
  const std::string message =
      inputError([&] { qb::writePlannerArenaDb("in.log", db, script("noop.sh", "exit 0")); });
  EXPECT_TRUE(contains(message, "wrote no database")) << message;
  EXPECT_TRUE(contains(message, db)) << message;
}

TEST_F(PlannerArena, RemovesAnExistingDatabaseBeforeTheToolRuns) {
  const std::string db = path("out.db");
  std::ofstream(db) << "old contents\n";
  // Appends, as OMPL's tool did before 1.5 (and does with -a).
  const std::string tool = script("append.sh", "echo new >> \"$3\"");
  qb::writePlannerArenaDb("in.log", db, tool);
  EXPECT_EQ(read(db), "new\n");
}

TEST_F(PlannerArena, RefusesADatabasePathThatIsADirectory) {
  const std::string db = path("adir");
  fs::create_directories(db);
  const std::string message = inputError(
      [&] { qb::writePlannerArenaDb("in.log", db, script("ok.sh", "echo x > \"$3\"")); });
  EXPECT_TRUE(contains(message, "is a directory")) << message;
  EXPECT_TRUE(fs::is_directory(db));
}

TEST_F(PlannerArena, OmplsToolConvertsARealBenchmarkLogIntoAnSqliteDatabase) {
  if (qb::findExecutable(qb::kStatisticsTool).empty())
    GTEST_SKIP() << qb::kStatisticsTool << " is not installed (Debian package ompl-demos)";
  ompl::RNG::setSeed(3);
  const qmp::problem::Problem problem = qmp::problem::makeBuiltin("builtin:hypercube-4");
  qb::BenchOptions options;
  options.planners = {"rrtconnect"};
  options.runs = 1;
  options.timeLimit = 2.0;
  options.quiet = true;
  options.logPath = path("bench.log");
  qb::runBenchmark(problem, options);

  const std::string db = path("bench.db");
  std::ofstream(db) << "not a database\n";
  qb::writePlannerArenaDb(options.logPath, db);
  EXPECT_EQ(read(db).rfind("SQLite format 3", 0), 0u);

  // A log it cannot read: the error names the tool and ends with what it said.
  const std::string message =
      inputError([&] { qb::writePlannerArenaDb(path("missing.log"), path("m.db")); });
  EXPECT_TRUE(contains(message, qb::kStatisticsTool)) << message;
  EXPECT_TRUE(contains(message, path("m.db"))) << message;
  EXPECT_TRUE(contains(message, "exit status")) << message;
  EXPECT_TRUE(contains(message, "missing.log")) << message;
}
