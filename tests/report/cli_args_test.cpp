// Command-line values a user mistypes: refused with the option named and a short reason,
// never wrapped into another value or handed to Cyclone to fail in its own words.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "cli_support.hpp"

namespace tf::testing {
namespace {

std::string hover() { return source_path("configs/scenarios/hover.yaml"); }
std::string default_manifest() { return source_path("deploy/default.yaml"); }

void expect_refused(const std::string& command, const std::string& option, const std::string& reason) {
  const CommandResult r = run_command(command);
  EXPECT_NE(r.exit_code, 0) << command << "\n" << r.output;
  EXPECT_NE(r.output.find(option), std::string::npos) << command << "\n" << r.output;
  EXPECT_NE(r.output.find(reason), std::string::npos) << command << "\n" << r.output;
  EXPECT_LT(r.output.size(), 400u) << "a short message, not a 300-digit bound\n" << r.output;
  EXPECT_EQ(r.output.find("Error (-1)"), std::string::npos) << r.output;
}

TEST(CliArgs, NegativeSeedIsRefusedNotWrapped) {
  expect_refused(trustfly() + " sim " + hover() + " --seed -3 --duration 0.1", "--seed", "non-negative integer");
  expect_refused(trustfly() + " up " + default_manifest() + " --dry-run --seed -3", "--seed", "non-negative integer");
  expect_refused(binary_path("services/plant/trustfly-plant") + " --scenario " + hover() + " --seed -3", "--seed",
                 "non-negative integer");
}

TEST(CliArgs, DomainAboveCyclonesLimitIsRefused) {
  expect_refused(trustfly() + " status --domain 233", "--domain", "[0, 232]");
  expect_refused(trustfly() + " up " + default_manifest() + " --dry-run --domain 300", "--domain", "[0, 232]");
  expect_refused(trustfly() + " topics --discover --domain 99999", "--domain", "[0, 232]");
  expect_refused(trustfly() + " replay /dev/null --domain 233", "--domain", "[0, 232]");
  expect_refused(binary_path("services/plant/trustfly-plant") + " --scenario " + hover() + " --domain 233", "--domain",
                 "[0, 232]");
}

TEST(CliArgs, NonPositiveDurationIsRefusedInFewWords) {
  expect_refused(trustfly() + " sim " + hover() + " --duration 0", "--duration", "positive number");
  expect_refused(trustfly() + " up " + default_manifest() + " --dry-run --duration -1", "--duration", "positive number");
}

TEST(CliArgs, GoodValuesStillPass) {
  const CommandResult r = run_command(trustfly() + " up " + default_manifest() + " --dry-run --domain 232 --seed 5 --duration 0.5");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("--domain 232"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--seed 5"), std::string::npos) << r.output;
}

// "--dry-run: start nothing": a fleet's vehicle scenarios are checked in a scratch
// directory that is removed, not written into a new runs/<time>/ of the working directory.
TEST(CliArgs, FleetDryRunLeavesNoRunDirectory) {
  char dir[] = "/tmp/cli-args-dry-run-XXXXXX";
  ASSERT_NE(::mkdtemp(dir), nullptr);
  const CommandResult r =
      run_command("cd " + std::string(dir) + " && " + trustfly() + " up " + source_path("deploy/fleet.yaml") + " --dry-run");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("plant-v2"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(std::string(dir) + "/runs")) << r.output;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace tf::testing

namespace tf::testing {
namespace {

TEST(CliArgs, MistypedSubcommandIsNamed) {
  const CommandResult top = run_command(trustfly() + " frobnicate");
  EXPECT_NE(top.exit_code, 0) << top.output;
  EXPECT_NE(top.output.find("unknown subcommand 'frobnicate'"), std::string::npos) << top.output;
  EXPECT_NE(top.output.find("sim"), std::string::npos) << "the subcommands are listed\n" << top.output;
  const CommandResult nested = run_command(trustfly() + " log inf x.mcap");
  EXPECT_NE(nested.exit_code, 0) << nested.output;
  EXPECT_NE(nested.output.find("trustfly log: unknown subcommand 'inf'"), std::string::npos) << nested.output;
  EXPECT_NE(nested.output.find("info"), std::string::npos) << nested.output;
  const CommandResult none = run_command(trustfly() + " log");
  EXPECT_NE(none.exit_code, 0) << none.output;
  EXPECT_NE(none.output.find("A subcommand is required"), std::string::npos) << none.output;
}

}  // namespace
}  // namespace tf::testing
