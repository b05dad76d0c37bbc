// Manifest loading and validation: every error names file:line and what was expected.
#include <gtest/gtest.h>

#include <algorithm>

#include <filesystem>
#include <map>
#include <fstream>

#include "tf/deploy/manifest_loader.hpp"

namespace {

using tf::deploy::LoadOptions;
using tf::deploy::Manifest;

std::string source(const std::string& rel) { return std::string(std::getenv("TRUSTFLY_SOURCE_DIR")) + "/" + rel; }

LoadOptions two_cpus() {
  LoadOptions o;
  o.cpu_count = 2;
  // The launcher passes the whole DDS topic table; these are the ones the shipped manifests name.
  o.known_topics = {"trustfly/state/true", "trustfly/reference/setpoint", "trustfly/learner/esn_weights"};
  return o;
}

// The scenario path is resolved against base_dir, so the shipped scenarios serve as files.
Manifest load(const std::string& text) {
  return tf::deploy::load_manifest_text(text, "m.yaml", source("deploy"), two_cpus());
}

const std::string kHead =
    "domain: 7\n"
    "scenario: ../configs/scenarios/thesis-5.6.3.yaml\n";

// Returns the ConfigError message of loading `text` (fails the test if it loads).
std::string error_of(const std::string& text) {
  try {
    load(text);
  } catch (const tf::config::ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError for:\n" << text;
  return "";
}

TEST(Manifest, ListFormWithEveryKey) {
  const Manifest m = load(kHead +
                          "mode: realtime\n"
                          "seed: 42\n"
                          "duration_s: 2.5\n"
                          "services:\n"
                          "  - name: ctl\n"
                          "    executable: trustfly-controller\n"
                          "    args: [--controller, adaptive]\n"
                          "    cpu: [0, 1]\n"
                          "    priority: {fifo: 20}\n"
                          "    env: {TF_X: '1'}\n"
                          "    restart: {policy: on-failure, backoff_s: 0.5, max_restarts: 2}\n"
                          "    ready: started\n"
                          "  - executable: trustfly-plant\n"
                          "    cpu: 1\n"
                          "    priority: {nice: -5}\n"
                          "    after: ctl\n");
  EXPECT_EQ(m.domain_id, 7u);
  EXPECT_EQ(m.mode, tf::deploy::RunMode::kRealtime);
  EXPECT_EQ(m.seed, 42u);
  EXPECT_EQ(m.duration_s, 2.5);
  ASSERT_EQ(m.services.size(), 2u);
  const auto& ctl = m.services[0];
  EXPECT_EQ(ctl.name, "ctl");
  EXPECT_EQ(ctl.args, (std::vector<std::string>{"--controller", "adaptive"}));
  EXPECT_EQ(ctl.cpus, (std::vector<int>{0, 1}));
  ASSERT_TRUE(ctl.priority);
  EXPECT_EQ(ctl.priority->kind, tf::deploy::Priority::Kind::kFifo);
  EXPECT_EQ(ctl.priority->value, 20);
  ASSERT_EQ(ctl.env.size(), 1u);
  EXPECT_EQ(ctl.env[0].name, "TF_X");
  EXPECT_EQ(ctl.restart.policy, tf::deploy::RestartPolicy::kOnFailure);
  EXPECT_EQ(ctl.restart.backoff_s, 0.5);
  EXPECT_EQ(ctl.restart.max_restarts, 2u);
  EXPECT_EQ(ctl.ready, tf::deploy::Readiness::kStarted);
  const auto& plant = m.services[1];
  EXPECT_EQ(plant.name, "plant");  // defaults to the executable without "trustfly-"
  EXPECT_EQ(plant.cpus, (std::vector<int>{1}));
  EXPECT_EQ(plant.priority->kind, tf::deploy::Priority::Kind::kNice);
  EXPECT_EQ(plant.priority->value, -5);
  EXPECT_EQ(plant.after, (std::vector<std::string>{"ctl"}));
  EXPECT_EQ(plant.restart.policy, tf::deploy::RestartPolicy::kNever);
  EXPECT_EQ(plant.ready, tf::deploy::Readiness::kHeartbeat);
  EXPECT_EQ(m.plant_index(), 1u);
  EXPECT_TRUE(std::filesystem::path(m.scenario_path).is_absolute());
  EXPECT_TRUE(std::filesystem::exists(m.scenario_path));
}

TEST(Manifest, MapFormTakesNamesFromKeys) {
  const Manifest m = load(kHead +
                          "services:\n"
                          "  dist: {executable: trustfly-disturbance}\n"
                          "  learner: {executable: trustfly-learner}\n");
  ASSERT_EQ(m.services.size(), 2u);
  EXPECT_EQ(m.services[0].name, "dist");
  EXPECT_EQ(m.services[1].name, "learner");
  EXPECT_FALSE(m.plant_index());
}

TEST(Manifest, ServiceArgumentsCarryTheTopLevelOptions) {
  const Manifest m = load(kHead +
                          "seed: 3\n"
                          "duration_s: 0.1\n"
                          "services:\n"
                          "  - {executable: trustfly-controller, args: [--log-level, warn]}\n");
  const auto args = tf::deploy::service_arguments(m, m.services[0]);
  const std::vector<std::string> expected{"--scenario", m.scenario_path, "--domain", "7",        "--mode",
                                          "lockstep",   "--seed",        "3",        "--duration", "0.1",
                                          "--log-level", "warn"};
  EXPECT_EQ(args, expected);
}

TEST(Manifest, PlantWaitsForALoggerOfEveryTopic) {
  auto plant_args = [](const std::string& services) {
    const Manifest m = load(kHead + "services:\n" + services);
    return tf::deploy::service_arguments(m, m.services[*m.plant_index()]);
  };
  auto waits = [](const std::vector<std::string>& a) {
    return std::find(a.begin(), a.end(), "--wait-for-recorders") != a.end();
  };
  EXPECT_FALSE(waits(plant_args("  - {executable: trustfly-plant}\n")));
  EXPECT_TRUE(waits(plant_args("  - {executable: trustfly-plant}\n  - {executable: trustfly-logger}\n")));
  // A logger of some topics may not read the states: the plant would wait in vain.
  EXPECT_FALSE(waits(plant_args("  - {executable: trustfly-plant}\n"
                                "  - {executable: trustfly-logger, args: [--include, command]}\n")));
  // Named in the plant's own args: not added a second time.
  const auto own = plant_args("  - {executable: trustfly-plant, args: [--wait-for-recorders, logger]}\n"
                              "  - {executable: trustfly-logger}\n");
  EXPECT_EQ(std::count(own.begin(), own.end(), "--wait-for-recorders"), 1);
}

TEST(ManifestValidation, UnknownTopLevelKeyNamesItsLineAndSuggests) {
  const std::string e = error_of(kHead + "servics: []\n");
  EXPECT_NE(e.find("m.yaml:3:1: unknown key 'servics'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'services'"), std::string::npos) << e;
}

TEST(ManifestValidation, UnknownServiceKeyNamesItsLine) {
  const std::string e = error_of(kHead +
                                 "services:\n"
                                 "  - executable: trustfly-plant\n"
                                 "    cpus: [0]\n");
  EXPECT_NE(e.find("m.yaml:5:5: unknown key 'cpus'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'cpu'"), std::string::npos) << e;
}

TEST(ManifestValidation, UnknownExecutable) {
  const std::string e = error_of(kHead +
                                 "services:\n"
                                 "  - executable: trustfly-plnt\n");
  EXPECT_NE(e.find("m.yaml:4:17:"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown executable 'trustfly-plnt'"), std::string::npos) << e;
  EXPECT_NE(e.find("trustfly-learner"), std::string::npos) << e;  // the list of known ones
}

TEST(ManifestValidation, CpuBeyondTheMachine) {
  const std::string e = error_of(kHead +
                                 "services:\n"
                                 "  - executable: trustfly-plant\n"
                                 "    cpu: [0, 2]\n");
  EXPECT_NE(e.find("m.yaml:5:14:"), std::string::npos) << e;
  EXPECT_NE(e.find("CPU 2 does not exist: this machine has 2 CPU(s), ids 0..1"), std::string::npos) << e;
  EXPECT_NE(error_of(kHead + "services:\n  - {executable: trustfly-plant, cpu: -1}\n").find("non-negative"),
            std::string::npos);
  EXPECT_NE(error_of(kHead + "services:\n  - {executable: trustfly-plant, cpu: [1, 1]}\n").find("listed twice"),
            std::string::npos);
}

TEST(ManifestValidation, StartOrderCycleIsSpelledOut) {
  const std::string e = error_of(kHead +
                                 "services:\n"
                                 "  a: {executable: trustfly-controller, after: [c]}\n"
                                 "  b: {executable: trustfly-disturbance, after: [a]}\n"
                                 "  c: {executable: trustfly-plant, after: [b]}\n");
  EXPECT_NE(e.find("m.yaml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("start-order cycle: a -> c -> b -> a"), std::string::npos) << e;
}

TEST(ManifestValidation, AfterUnknownServiceOrItself) {
  EXPECT_NE(error_of(kHead + "services:\n  a: {executable: trustfly-plant, after: [b]}\n")
                .find("m.yaml:4:42: 'a.after': unknown service 'b'"),
            std::string::npos);
  EXPECT_NE(error_of(kHead + "services:\n  a: {executable: trustfly-plant, after: a}\n").find("after itself"),
            std::string::npos);
}

TEST(ManifestValidation, RestartPolicyParsing) {
  const Manifest shorthand = load(kHead + "services:\n  - {executable: trustfly-learner, restart: on-failure}\n");
  EXPECT_EQ(shorthand.services[0].restart.policy, tf::deploy::RestartPolicy::kOnFailure);
  EXPECT_EQ(shorthand.services[0].restart.backoff_s, 1.0);  // defaults
  EXPECT_EQ(shorthand.services[0].restart.max_restarts, 3u);
  const std::string bad_policy =
      error_of(kHead + "services:\n  - executable: trustfly-learner\n    restart: {policy: always}\n");
  EXPECT_NE(bad_policy.find("m.yaml:5:23:"), std::string::npos) << bad_policy;
  EXPECT_NE(bad_policy.find("expected 'never' or 'on-failure', got 'always'"), std::string::npos) << bad_policy;
  const std::string bad_backoff =
      error_of(kHead + "services:\n  - {executable: trustfly-learner, restart: {policy: never, backoff_s: -1}}\n");
  EXPECT_NE(bad_backoff.find("backoff_s"), std::string::npos) << bad_backoff;
  const std::string bad_max = error_of(
      kHead + "services:\n  - {executable: trustfly-learner, restart: {policy: on-failure, max_restarts: 1.5}}\n");
  EXPECT_NE(bad_max.find("expected an integer in [0, 100]"), std::string::npos) << bad_max;
  const std::string bad_key =
      error_of(kHead + "services:\n  - {executable: trustfly-learner, restart: {policy: never, backof_s: 1}}\n");
  EXPECT_NE(bad_key.find("did you mean 'backoff_s'"), std::string::npos) << bad_key;
}

TEST(ManifestValidation, PriorityRanges) {
  EXPECT_NE(error_of(kHead + "services:\n  - {executable: trustfly-plant, priority: {fifo: 0}}\n")
                .find("expected an integer in [1, 99]"),
            std::string::npos);
  EXPECT_NE(error_of(kHead + "services:\n  - {executable: trustfly-plant, priority: {fifo: 5, nice: 1}}\n")
                .find("exactly one"),
            std::string::npos);
}

TEST(ManifestValidation, LauncherOwnedArgumentsAreRejected) {
  const std::string e = error_of(kHead + "services:\n  - {executable: trustfly-plant, args: [--domain=3]}\n");
  EXPECT_NE(e.find("'--domain' is set by the launcher"), std::string::npos) << e;
}

// `args: --controller esn` would reach the service as ONE argument "--controller esn",
// which it refuses only when started; the dry run's plan printed it like two.
TEST(ManifestValidation, ArgsAsOneStringWithSpacesIsRejected) {
  const std::string e =
      error_of(kHead + "services:\n  - executable: trustfly-controller\n    args: --controller esn\n");
  EXPECT_NE(e.find("m.yaml:5:11: 'services[0].args': expected a list of arguments, e.g. [--controller, esn]"),
            std::string::npos)
      << e;
  const Manifest one = load(kHead + "services:\n  - {executable: trustfly-controller, args: --verbose}\n");
  EXPECT_EQ(one.services.at(0).args, std::vector<std::string>{"--verbose"});
}

TEST(ManifestValidation, MissingFilesAndUnknownForeignTopics) {
  const std::string scenario = error_of("domain: 1\nscenario: nope.yaml\nservices: []\n");
  EXPECT_NE(scenario.find("m.yaml:2:11: 'scenario': scenario file 'nope.yaml' does not exist"), std::string::npos)
      << scenario;
  const std::string topic =
      error_of(kHead + "foreign_roles: [trustfly/reference/setpoin]\nservices:\n  - {executable: trustfly-plant}\n");
  EXPECT_NE(topic.find("m.yaml:3:17:"), std::string::npos) << topic;
  EXPECT_NE(topic.find("unknown topic 'trustfly/reference/setpoin'"), std::string::npos) << topic;
  const std::string config = error_of(kHead + "services:\n  - {executable: trustfly-learner, config: {esn: x.yaml}}\n");
  EXPECT_NE(config.find("config file 'x.yaml' does not exist"), std::string::npos) << config;
}

TEST(ManifestValidation, DuplicateNamesAndTwoPlants) {
  EXPECT_NE(error_of(kHead + "services:\n  - {name: a, executable: trustfly-plant}\n"
                             "  - {name: a, executable: trustfly-controller}\n")
                .find("m.yaml:5:5: service name 'a' is already used at m.yaml:4:5"),
            std::string::npos);
  EXPECT_NE(error_of(kHead + "services:\n  - {name: a, executable: trustfly-plant}\n"
                             "  - {name: b, executable: trustfly-plant}\n")
                .find("a second plant"),
            std::string::npos);
}

TEST(ManifestValidation, DomainRange) {
  const std::string e = error_of("domain: 300\nscenario: ../configs/scenarios/hover.yaml\nservices: []\n");
  EXPECT_NE(e.find("m.yaml:1:9: 'domain': expected an integer in [0, 232]"), std::string::npos) << e;
}

TEST(ShippedManifests, EveryDeployManifestLoads) {
  std::size_t count = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(source("deploy"))) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    LoadOptions o = two_cpus();
    EXPECT_NO_THROW(tf::deploy::load_manifest(entry.path().string(), o));
    ++count;
  }
  EXPECT_GE(count, 10u);  // default, four maneuvers, real time x2, foreign reference, two hosts x2
}

TEST(ShippedManifests, EachServiceSetHasItsOwnDomain) {
  // Two shipped sets started side by side must not fly in each other's topics; only the
  // halves of one layout (the manifests of one directory under deploy/) share a domain.
  std::map<std::uint32_t, std::filesystem::path> set_of_domain;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(source("deploy"))) {
    if (entry.path().extension() != ".yaml") continue;
    const auto m = tf::deploy::load_manifest(entry.path().string(), two_cpus());
    const auto set = entry.path().parent_path() == source("deploy") ? entry.path() : entry.path().parent_path();
    const auto [it, inserted] = set_of_domain.emplace(m.domain_id, set);
    EXPECT_TRUE(inserted || it->second == set)
        << entry.path() << " uses domain " << m.domain_id << " as " << it->second << " does";
  }
}

}  // namespace
