#include "wdt/core/cli.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "wdt/core/error.hpp"
#include "wdt/core/file_io.hpp"
#include "wdt/core/output_dir.hpp"

namespace wdt {
namespace {

namespace fs = std::filesystem;

// Parses args (without the program name) with one bounded option of each kind.
struct Parsed {
  int threads = 0;
  double noise = 0.5;
  std::optional<int> rc;
  std::string error;
};
Parsed parse(std::vector<std::string> args) {
  Parsed p;
  CLI::App app{"test"};
  BoundedOptions bounded;
  bounded.add(app, "--threads", p.threads, 0, 256, "threads");
  bounded.add(app, "--noise", p.noise, 0.0, 1.0, "noise");
  args.insert(args.begin(), "tool");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  testing::internal::CaptureStderr();
  p.rc = parse_command_line(app, "tool", static_cast<int>(argv.size()), argv.data());
  p.error = testing::internal::GetCapturedStderr();
  if (!p.rc) {
    try {
      bounded.check();
    } catch (const Error& e) {
      p.error = e.what();
    }
  }
  return p;
}

TEST(Cli, BoundedOptionsRejectOutOfRangeValuesAlike) {
  // CLI11 alone reads "-1" into an unsigned as 2^64 - 1; the wide read keeps the sign.
  EXPECT_EQ(parse({"--threads", "-1"}).error, "--threads: must be in 0..256 (got -1)");
  EXPECT_EQ(parse({"--threads", "257"}).error, "--threads: must be in 0..256 (got 257)");
  EXPECT_EQ(parse({"--threads", "2000000000000"}).error, "--threads: must be in 0..256 (got 2000000000000)");
  EXPECT_EQ(parse({"--noise", "nan"}).error, "--noise: must be in 0..1 (got nan)");
  EXPECT_EQ(parse({"--noise", "-0.5"}).error, "--noise: must be in 0..1 (got -0.5)");
  const Parsed ok = parse({"--threads", "8", "--noise", "0.25"});
  EXPECT_FALSE(ok.rc);
  EXPECT_EQ(ok.error, "");
  EXPECT_EQ(ok.threads, 8);
  EXPECT_EQ(ok.noise, 0.25);
  EXPECT_EQ(parse({}).threads, 0);  // defaults are kept
}

TEST(Cli, ParseErrorsExit2WithOneLine) {
  for (const auto& args :
       std::vector<std::vector<std::string>>{{"--bogus"}, {"--threads", "x"}, {"--threads"}}) {
    const Parsed p = parse(args);
    ASSERT_TRUE(p.rc);
    EXPECT_EQ(*p.rc, 2) << args[0];
    EXPECT_EQ(p.error.rfind("tool: error: ", 0), 0u) << p.error;
    EXPECT_EQ(p.error.find('\n'), p.error.size() - 1) << "one line: " << p.error;
  }
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(WDT_BINARY_DIR) / "test_tmp" / "output_dir" / name;
  fs::remove_all(d);
  fs::create_directories(d.parent_path());
  return d;
}

TEST(StagedOutputDir, ReplacesTheFolderAsOneSet) {
  const fs::path dir = fresh_dir("set");
  {
    StagedOutputDir out(dir, "table1.md");
    write_file_atomic(out.staging() / "table1.md", "first\n");
    write_file_atomic(out.staging() / "trajectories" / "P1.png", "picture\n");
    EXPECT_FALSE(fs::exists(dir));  // nothing visible before the commit
    out.commit();
  }
  EXPECT_EQ(read_file(dir / "table1.md"), "first\n");
  {
    StagedOutputDir out(dir, "table1.md");
    write_file_atomic(out.staging() / "table1.md", "second\n");
    out.commit();
  }
  EXPECT_EQ(read_file(dir / "table1.md"), "second\n");
  EXPECT_FALSE(fs::exists(dir / "trajectories" / "P1.png"));  // no older picture beside new tables
  {
    StagedOutputDir out(dir, "table1.md");  // a run that fails before commit leaves the previous results
    write_file_atomic(out.staging() / "table1.md", "failed\n");
  }
  EXPECT_EQ(read_file(dir / "table1.md"), "second\n");
  for (const auto& e : fs::directory_iterator(dir.parent_path()))
    EXPECT_EQ(e.path().filename().string().find(".staging."), std::string::npos) << e.path();
}

// A run killed mid-way (second Ctrl-C, SIGKILL) leaves its staging folder, or the previous results
// renamed aside; the next run on the folder cleans up and restores them.
TEST(StagedOutputDir, CleansUpAfterAKilledRun) {
  const fs::path dir = fresh_dir("killed");
  const fs::path stale = dir.parent_path() / ".killed.staging.999999";
  const fs::path aside = dir.parent_path() / ".killed.old.999999";
  write_file_atomic(stale / "table1.md", "half\n");
  write_file_atomic(aside / "table1.md", "previous\n");
  {
    StagedOutputDir out(dir, "table1.md");
    EXPECT_FALSE(fs::exists(stale));
    EXPECT_FALSE(fs::exists(aside));
    EXPECT_EQ(read_file(dir / "table1.md"), "previous\n");
  }
  EXPECT_EQ(read_file(dir / "table1.md"), "previous\n");
}

TEST(StagedOutputDir, RefusesAFolderInUse) {
  const fs::path dir = fresh_dir("busy");
  StagedOutputDir first(dir, "table1.md");
  try {
    StagedOutputDir second(dir, "table1.md");
    ADD_FAILURE() << "two runs on one folder";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--out: in use by another run"), std::string::npos) << e.what();
  }
}

TEST(StagedOutputDir, RefusesUnusablePathsBeforeAnyWork) {
  const fs::path file = fresh_dir("a_file");
  write_file_atomic(file, "x\n");
  const auto error_of = [](const fs::path& p) -> std::string {
    try {
      StagedOutputDir out(p, "table1.md");
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error_of(""), "--out: must not be empty (give a folder)");
  EXPECT_EQ(error_of(file), file.string() + ": --out: exists and is not a folder");
  EXPECT_NE(error_of(file / "sub").find("--out: cannot create the folder"), std::string::npos)
      << error_of(file / "sub");
  // A folder of other files (maps/, the source tree) is never replaced; nor one holding the cwd.
  const fs::path others = fresh_dir("others");
  write_file_atomic(others / "P.yaml", "wdt_map: 1\n");
  EXPECT_NE(error_of(others).find("exists and holds other files (no table1.md)"), std::string::npos)
      << error_of(others);
  EXPECT_TRUE(fs::exists(others / "P.yaml"));
  EXPECT_NE(error_of(".").find("holds the current folder"), std::string::npos) << error_of(".");
  EXPECT_NE(error_of(fs::current_path().parent_path()).find("holds the current folder"), std::string::npos);
}

}  // namespace
}  // namespace wdt
