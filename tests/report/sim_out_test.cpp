// `trustfly sim --out DIR` writes DIR/run.mcap in the logger's format: the values read
// back through libs/mcap and the CDR codec equal the run's CSV (written from the same
// run record, independently of the MCAP path), the channels carry the logger's schema
// and metadata, the scenario travels in a Metadata record, the same seed gives the
// same bytes, and `trustfly log info` reads the file.
#include <gtest/gtest.h>

#include <map>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "tf/dds/cdr_codec.hpp"
#include "tf/dds/topic_table.hpp"
#include "tf/idl/idl_text.hpp"
#include "tf/mcap/reader.hpp"
#include "tf/service/mcap_channels.hpp"
#include "tf/service/run_log.hpp"

namespace {

using namespace tf::testing;

constexpr const char* kScenario = "configs/scenarios/thesis-5.6.3.yaml";  // Ts = 0.02 s, ESN available
constexpr int kSteps = 40;                                               // --duration 0.8

std::filesystem::path sim_out(const std::string& name, const std::string& controller) {
  const auto dir = test_dir(name);
  const auto r = run_command(trustfly() + " sim " + source_path(kScenario) + " --controller " + controller +
                             " --seeds 1 --duration 0.8 --jobs 1 --out " + dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return dir;
}

struct ByTopic {
  std::map<std::string, std::vector<std::vector<std::byte>>> data;
  std::map<std::string, std::vector<std::pair<std::uint64_t, std::uint64_t>>> times;  // log, publish
};

ByTopic read_all(const std::filesystem::path& file) {
  ByTopic out;
  tf::mcap::Reader reader(file);
  reader.for_each_message([&](const tf::mcap::Channel& c, const tf::mcap::MessageView& m) {
    out.data[c.topic].emplace_back(m.data.begin(), m.data.end());
    out.times[c.topic].emplace_back(m.log_time_ns, m.publish_time_ns);
  });
  return out;
}

TEST(SimOut, TheLogHoldsTheRunAsTheCsvRecordsIt) {
  const auto dir = sim_out("esn", "esn");
  const auto file = dir / "run.mcap";
  ASSERT_TRUE(std::filesystem::exists(file));
  const auto report = tf::mcap::validate(file);
  const Csv csv = read_csv(dir / "esn_seed1.csv");
  ASSERT_EQ(csv.rows.size(), static_cast<std::size_t>(kSteps + 1));

  const ByTopic logged = read_all(file);
  for (const char* topic : {"trustfly/state/true", "trustfly/state/measured", "trustfly/actuator/command",
                            "trustfly/disturbance/wrench", "trustfly/controller/status", "trustfly/reference/setpoint",
                            "trustfly/learner/residual"}) {
    ASSERT_EQ(logged.data.count(topic), 1u) << topic;
    EXPECT_EQ(logged.data.at(topic).size(), static_cast<std::size_t>(kSteps + 1)) << topic;
  }
  ASSERT_EQ(logged.data.count("trustfly/learner/esn_weights"), 1u);
  EXPECT_GT(logged.data.at("trustfly/learner/esn_weights").size(), 0u);

  const auto& states = logged.data.at("trustfly/state/true");
  const auto& commands = logged.data.at("trustfly/actuator/command");
  const auto& references = logged.data.at("trustfly/reference/setpoint");
  const auto& wrenches = logged.data.at("trustfly/disturbance/wrench");
  const auto& residuals = logged.data.at("trustfly/learner/residual");
  int labels = 0;
  for (std::size_t k = 0; k <= static_cast<std::size_t>(kSteps); ++k) {
    const auto s = tf::dds::decode<trustfly_VehicleState>(states[k]);
    EXPECT_EQ(s->step, k);
    EXPECT_EQ(s->sim_time_s, csv.at(k, "time_s"));
    // Deterministic stamps: every time is the step's simulation time in ns.
    const auto t_ns = tf::service::sim_time_ns(csv.at(k, "time_s"));
    EXPECT_EQ(logged.times.at("trustfly/state/true")[k].first, t_ns);
    EXPECT_EQ(logged.times.at("trustfly/state/true")[k].second, t_ns);
    EXPECT_EQ(s->source_wall_time_ns, static_cast<std::int64_t>(t_ns));
    EXPECT_EQ(s->position_ned_m[0], csv.at(k, "p_n_m"));
    EXPECT_EQ(s->position_ned_m[1], csv.at(k, "p_e_m"));
    EXPECT_EQ(s->position_ned_m[2], csv.at(k, "p_d_m"));
    EXPECT_EQ(s->velocity_ned_mps[2], csv.at(k, "v_d_mps"));
    EXPECT_EQ(s->rotor_speed_radps[3], csv.at(k, "w4_radps"));
    EXPECT_EQ(s->mass_kg, csv.at(k, "true_mass_kg"));
    const auto r = tf::dds::decode<trustfly_ReferenceSetpoint>(references[k]);
    EXPECT_EQ(r->position_ned_m[0], csv.at(k, "ref_p_n_m"));
    EXPECT_EQ(r->position_ned_m[2], csv.at(k, "ref_p_d_m"));
    EXPECT_EQ(r->yaw_rad, csv.at(k, "ref_yaw_rad"));
    if (k < static_cast<std::size_t>(kSteps)) {  // the CSV's last row has no command
      const auto c = tf::dds::decode<trustfly_ActuatorCommand>(commands[k]);
      EXPECT_EQ(c->thrust_N, csv.at(k, "thrust_N"));
      EXPECT_EQ(c->torque_body_Nm[1], csv.at(k, "tau_y_Nm"));
      EXPECT_EQ(c->rotor_speed_cmd_radps[0], csv.at(k, "cmd_w1_radps"));
      EXPECT_STREQ(c->controller_id, "esn");
      const auto w = tf::dds::decode<trustfly_DisturbanceWrench>(wrenches[k]);
      EXPECT_EQ(w->force_ned_N[0], csv.at(k, "dist_f_n_N"));
      EXPECT_EQ(w->torque_body_Nm[2], csv.at(k, "dist_tau_z_Nm"));
    }
    // As trustfly-learner reports step k: the prediction y[k] and the label of k-1.
    const auto e = tf::dds::decode<trustfly_ResidualEstimate>(residuals[k]);
    EXPECT_EQ(e->step, k);
    EXPECT_EQ(e->force_estimate_ned_N[0], csv.at(k, "esn_pred_f_n_N"));
    EXPECT_EQ(e->torque_estimate_body_Nm[2], csv.at(k, "esn_pred_tau_z_Nm"));
    if (k == 0) {
      EXPECT_FALSE(e->label_valid);
    } else {
      EXPECT_EQ(e->label_valid ? 1.0 : 0.0, csv.at(k - 1, "esn_label_valid")) << k;
      if (e->label_valid) {
        ++labels;
        EXPECT_EQ(e->force_label_ned_N[1], csv.at(k - 1, "esn_label_f_e_N"));
        EXPECT_EQ(e->torque_label_body_Nm[0], csv.at(k - 1, "esn_label_tau_x_Nm"));
      }
    }
  }
  EXPECT_GT(labels, kSteps / 2);
  const auto snapshot = tf::dds::decode<trustfly_EsnWeightSnapshot>(logged.data.at("trustfly/learner/esn_weights").back());
  EXPECT_EQ(snapshot->output_count, 6u);
  EXPECT_EQ(snapshot->readout_weights_rowmajor._length, 6u * snapshot->feature_count);
  EXPECT_GT(snapshot->version, 0u);

  // The logger's format: schema = scoped type with the whole IDL, channel metadata from
  // the same table.
  tf::mcap::Reader reader(file);
  const auto& summary = reader.summary();
  EXPECT_EQ(report.channel_count, summary.channels.size());
  const std::string_view idl = tf::idl::trustfly_idl_text();
  for (const auto& [id, channel] : summary.channels) {
    const tf::dds::TopicSpec* spec = tf::dds::find_topic_by_name(channel.topic);
    ASSERT_NE(spec, nullptr) << channel.topic;
    EXPECT_EQ(channel.message_encoding, "cdr");
    EXPECT_EQ(channel.metadata, tf::service::channel_metadata(*spec));
    const auto& schema = summary.schemas.at(channel.schema_id);
    EXPECT_EQ(schema.name, spec->type_name);
    EXPECT_EQ(schema.encoding, "omgidl");
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(schema.data.data()), schema.data.size()), idl);
  }

  // The scenario and seed, as a Metadata record.
  const auto records = reader.metadata();
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0].name, tf::service::kRunMetadataName);
  const auto run = tf::service::run_description(records[0].metadata, file.string());
  EXPECT_EQ(run.seed, 1u);
  EXPECT_EQ(run.controller, "esn");
  EXPECT_EQ(run.duration_s, 0.8);
  EXPECT_EQ(run.scenario_yaml, read_file(source_path(kScenario)));
  EXPECT_EQ(run.vehicle_yaml, read_file(source_path("configs/vehicles/" + run.vehicle_ref + ".yaml")));

  const auto info = run_command(trustfly() + " log info " + file.string());
  EXPECT_EQ(info.exit_code, 0) << info.output;
  EXPECT_NE(info.output.find("trustfly/learner/residual"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("metadata:  trustfly_run"), std::string::npos) << info.output;
  // --json parses, even for a file whose name holds quotes and control characters.
  std::string odd_name = "run \"odd\" \\ name";
  for (char c = 1; c < 0x20; ++c) odd_name += c;
  const auto odd_file = dir / (odd_name + ".mcap");
  std::filesystem::copy_file(file, odd_file);
  const auto info_json = run_shell(trustfly() + " log info --json '" + odd_file.string() + "'");
  EXPECT_EQ(info_json.exit_code, 0) << info_json.output;
  const auto info_parsed = nlohmann::json::parse(info_json.output);
  EXPECT_EQ(info_parsed.at("file").get<std::string>(), odd_file.string());
  EXPECT_EQ(info_parsed.at("metadata"), nlohmann::json::array({"trustfly_run"}));
  EXPECT_EQ(info_parsed.at("messages").get<std::uint64_t>(), report.message_count);
  std::filesystem::remove_all(dir);
}

TEST(SimOut, TheSameSeedGivesTheSameBytes) {
  const auto a = sim_out("a", "nominal");
  const auto b = sim_out("b", "nominal");
  const std::string bytes_a = read_file(a / "run.mcap");
  ASSERT_GT(bytes_a.size(), 1000u);
  EXPECT_TRUE(bytes_a == read_file(b / "run.mcap")) << "two runs of the same seed wrote different files";
  // A nominal run has no learner: no ESN topics.
  const ByTopic logged = read_all(a / "run.mcap");
  EXPECT_EQ(logged.data.count("trustfly/learner/residual"), 0u);
  EXPECT_EQ(logged.data.count("trustfly/learner/esn_weights"), 0u);
  std::filesystem::remove_all(a);
  std::filesystem::remove_all(b);
}

TEST(SimOut, SeveralRunsGetOneLogEach) {
  const auto dir = test_dir("multi");
  const auto r = run_command(trustfly() + " sim " + source_path(kScenario) +
                             " --controller nominal --seeds 2 --duration 0.2 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "run.mcap"));
  for (const char* name : {"nominal_seed1.mcap", "nominal_seed2.mcap"}) {
    ASSERT_TRUE(std::filesystem::exists(dir / name)) << name;
    tf::mcap::Reader reader(dir / name);
    const auto run = tf::service::run_description(reader.metadata().at(0).metadata, name);
    EXPECT_EQ(std::string("nominal_seed") + std::to_string(run.seed) + ".mcap", name);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace

namespace {

TEST(SimOut, BadRunMetadataIsRefusedNamingTheFileAndKey) {
  tf::service::RunDescription run;
  run.scenario_name = "x";
  run.scenario_yaml = "name: x\n";
  run.vehicle_ref = "../../../../../outside.yaml";
  run.vehicle_yaml = "mass_kg: 1\n";
  run.controller = "nominal";
  auto metadata = tf::service::to_metadata(run);
  const auto back = tf::service::run_description(metadata, "f.mcap");
  EXPECT_EQ(back.vehicle_ref, run.vehicle_ref);
  // A vehicle path leading out of the scratch tree is written inside it, never where it points.
  const auto top = tf::testing::test_dir("meta");
  const auto dir = top / "a" / "b" / "c";  // the vehicle path leads to top/outside.yaml
  std::filesystem::create_directories(dir);
  const auto outside = (dir / "configs" / "scenarios" / run.vehicle_ref).lexically_normal();
  ASSERT_FALSE(std::filesystem::exists(outside)) << outside;
  try {
    tf::service::rebuild_scenario(run, dir, "f.mcap");
    FAIL() << "a scenario without its required keys was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("f.mcap: the recorded scenario does not load"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(outside)) << outside;
  EXPECT_TRUE(std::filesystem::exists(dir / "recorded-vehicle.yaml"));
  metadata.erase("seed");
  try {
    tf::service::run_description(metadata, "f.mcap");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("f.mcap: metadata 'trustfly_run' has no key 'seed'"), std::string::npos)
        << e.what();
  }
  metadata["seed"] = "-3";
  EXPECT_THROW(tf::service::run_description(metadata, "f.mcap"), std::runtime_error);
  metadata["seed"] = "3";
  metadata["duration_s"] = "2 s";
  EXPECT_THROW(tf::service::run_description(metadata, "f.mcap"), std::runtime_error);
  std::filesystem::remove_all(top);
}

}  // namespace
