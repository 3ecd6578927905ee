// The command line (solver/app/command_line.cpp) and the log's helpers
// (solver/app/run_log.cpp).
#include <cctype>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "app/command_line.hpp"
#include "app/run_log.hpp"

namespace mmale {
namespace {

CommandLine parse(std::vector<const char*> args) {
  args.insert(args.begin(), "mmale");
  return parse_command_line(static_cast<int>(args.size()), args.data());
}

TEST(CommandLine, RunCheckHelpVersion) {
  const CommandLine run = parse({"cases/column.toml", "--output", "out", "--quiet"});
  EXPECT_EQ(run.mode, CommandLine::Mode::run);
  EXPECT_EQ(run.case_path, "cases/column.toml");
  EXPECT_EQ(run.output_dir, "out");
  EXPECT_TRUE(run.quiet);
  const CommandLine defaults = parse({"cases/column.toml"});
  EXPECT_EQ(defaults.output_dir, "column.out");
  EXPECT_FALSE(defaults.quiet);
  EXPECT_EQ(parse({"--check", "a.toml"}).mode, CommandLine::Mode::check);
  EXPECT_EQ(parse({"a.toml", "--help"}).mode, CommandLine::Mode::help);
  EXPECT_EQ(parse({"--version"}).mode, CommandLine::Mode::version);
  EXPECT_EQ(parse({"a.toml", "--restart", "a.out/a.checkpoint"}).restart, "a.out/a.checkpoint");
  EXPECT_EQ(defaults.restart, "");
}

TEST(CommandLine, UsageErrors) {
  EXPECT_THROW(parse({}), UsageError);
  EXPECT_THROW(parse({"a.toml", "b.toml"}), UsageError);
  EXPECT_THROW(parse({"a.toml", "--output"}), UsageError);
  EXPECT_THROW(parse({"a.toml", "--fast"}), UsageError);
  EXPECT_THROW(parse({"--check", "a.toml", "--output", "x"}), UsageError);
  EXPECT_THROW(parse({"a.toml", "--restart"}), UsageError);
  EXPECT_THROW(parse({"a.toml", "--restart", ""}), UsageError);
  EXPECT_THROW(parse({"--check", "a.toml", "--restart", "c"}), UsageError);
}

TEST(RunLog, DurationsAndEstimatedTimeLeft) {
  EXPECT_EQ(format_duration(3.24), "3.2 s");
  EXPECT_EQ(format_duration(245.0), "4 min 05 s");
  EXPECT_EQ(format_duration(7380.0), "2 h 03 min");
  EXPECT_EQ(format_duration(-1.0), "?");
  EXPECT_DOUBLE_EQ(estimated_seconds_left(10.0, 0.25, 1.0), 30.0);
  EXPECT_DOUBLE_EQ(estimated_seconds_left(10.0, 1.0, 1.0), 0.0);
  EXPECT_LT(estimated_seconds_left(0.0, 0.0, 1.0), 0.0);
}

// The log's start and finish lines carry the wall-clock time, UTC, ISO 8601.
TEST(RunLog, TimestampsAreUtcIso8601) {
  const std::string t = utc_timestamp();  // YYYY-MM-DDThh:mm:ssZ
  const std::string shape = "dddd-dd-ddTdd:dd:ddZ";
  ASSERT_EQ(t.size(), shape.size()) << t;
  for (std::size_t i = 0; i < t.size(); ++i)
    EXPECT_TRUE(shape[i] == 'd' ? std::isdigit(static_cast<unsigned char>(t[i])) != 0 : t[i] == shape[i]) << t;
  EXPECT_EQ(t.substr(0, 2), "20");
}

TEST(RunLog, FileGetsEverythingEvenWhenQuiet) {
  const std::string path = ::testing::TempDir() + "quiet.log";
  {
    RunLog log(false, true);
    log.open_file(path);
    log.info("starting");
    log.progress("step 1");
    log.error("it broke");
  }
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  EXPECT_NE(text.find("] starting\n"), std::string::npos) << text;
  EXPECT_NE(text.find("] step 1\n"), std::string::npos) << text;
  EXPECT_NE(text.find("] error: it broke\n"), std::string::npos) << text;
  EXPECT_EQ(text.find("[ "), 0u) << text;  // the elapsed-time stamp
  EXPECT_THROW(RunLog(false, true).open_file("/proc/no/such/dir/x.log"), std::runtime_error);
}

}  // namespace
}  // namespace mmale
