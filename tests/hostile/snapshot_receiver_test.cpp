// The controller's learner inputs against bad samples, in one process over real DDS (two
// participants on one domain: "ours" plays the learner, "theirs" a second writer):
//  - the CDR check of a snapshot's fixed fields (tf/bridge/snapshot_cdr.hpp) against the
//    codec's own encoding: exact size accepted; longer sequence, other sizes, truncated
//    or foreign-encapsulated bytes refused for the right reason;
//  - SnapshotReceiver: the adopted learner's snapshots delivered into storage that never
//    moves, its oversize / wrong-size snapshots refused before decoding without a heap
//    allocation, another participant's snapshots counted as foreign and never delivered,
//    not even when stamped in the future (which must not hide later genuine ones);
//  - LearnerAdoption: the first learner heartbeat adopts its participant, a second
//    participant's claim is counted and ignored, a finished learner is given up and the
//    next one adopted;
//  - the wire-refusal counter reads Cyclone's own wording.
#include <gtest/gtest.h>

#include <thread>

#include "../../services/controller/learner_adoption.hpp"
#include "../../services/controller/snapshot_receiver.hpp"
#include "../support/child_process.hpp"
#include "../support/heap_counter.hpp"
#include "tf/bridge/snapshot.hpp"
#include "tf/bridge/snapshot_cdr.hpp"
#include "tf/dds/cdr_codec.hpp"
#include "tf/dds/wire_refusals.hpp"

using namespace std::chrono_literals;
using tf::esn::SnapshotDecision;

namespace {

constexpr std::uint32_t kFeatures = 101;
constexpr std::uint32_t kOutputs = 6;

trustfly_EsnWeightSnapshot snapshot(std::vector<double>& weights, std::uint64_t version,
                                    std::uint32_t feature_count = kFeatures) {
  tf::esn::SnapshotView view;
  view.version = version;
  view.trained_through_step = version;
  view.reservoir_fingerprint = 77;
  view.feature_count = feature_count;
  view.output_count = kOutputs;
  view.weights_rowmajor = weights;
  return tf::bridge::to_message({1, version, 0.0, 0}, view, {});
}

tf::dds::Guid guid_of(const tf::dds::Participant& p) {
  dds_guid_t g{};
  EXPECT_EQ(dds_get_guid(p.handle(), &g), DDS_RETCODE_OK);
  return tf::dds::Guid::from(g);
}

tf::dds::QosOverrides weights_qos() {
  tf::dds::QosOverrides q;
  q.deadline = std::chrono::nanoseconds(0);
  return q;
}

}  // namespace

TEST(SnapshotCdr, AcceptsExactlyTheReadoutsSizeAndNamesWhatIsWrongOtherwise) {
  std::vector<double> w(kFeatures * kOutputs, 0.5);
  const auto exact = tf::dds::encode(snapshot(w, 1));
  EXPECT_EQ(exact.size(), tf::bridge::snapshot_cdr_size(kFeatures * kOutputs));
  tf::bridge::SnapshotCdrHeader h;
  EXPECT_EQ(tf::bridge::check_snapshot_cdr(exact, exact.size(), kFeatures, kOutputs, &h), SnapshotDecision::kAccept);
  EXPECT_EQ(h.weight_count, kFeatures * kOutputs);
  EXPECT_EQ(h.version, 1u);
  // Only the prefix is needed.
  EXPECT_EQ(tf::bridge::check_snapshot_cdr(std::span(exact).first(tf::bridge::kSnapshotCdrPrefixBytes), exact.size(),
                                           kFeatures, kOutputs),
            SnapshotDecision::kAccept);

  std::vector<double> longer(2 * kFeatures * kOutputs, 0.5);
  const auto oversize = tf::dds::encode(snapshot(longer, 2));
  EXPECT_EQ(tf::bridge::check_snapshot_cdr(oversize, oversize.size(), kFeatures, kOutputs), SnapshotDecision::kOversize);
  std::vector<double> shorter(kFeatures * kOutputs - 6, 0.5);
  const auto other = tf::dds::encode(snapshot(shorter, 3, kFeatures - 1));
  EXPECT_EQ(tf::bridge::check_snapshot_cdr(other, other.size(), kFeatures, kOutputs),
            SnapshotDecision::kWrongDimensions);
  // Right counts, but the weights cut off: the sequence runs past the payload.
  EXPECT_EQ(tf::bridge::check_snapshot_cdr(exact, exact.size() - 64, kFeatures, kOutputs),
            SnapshotDecision::kMalformed);
  auto bad_header = exact;
  bad_header[1] = std::byte{0x02};  // PL_CDR: not a @final type's encoding
  EXPECT_EQ(tf::bridge::check_snapshot_cdr(bad_header, bad_header.size(), kFeatures, kOutputs),
            SnapshotDecision::kMalformed);
  EXPECT_EQ(tf::bridge::check_snapshot_cdr(std::span(exact).first(20), 20, kFeatures, kOutputs),
            SnapshotDecision::kMalformed);
}

TEST(SnapshotReceiver, DeliversTheAdoptedLearnersSnapshotsOnlyAndRefusesBadSizesWithoutAllocating) {
  const auto domain = tf::testing::test_domain_id(71);
  tf::dds::Participant ours({domain, {}});
  tf::dds::Participant theirs({domain, {}});
  tf::dds::Writer<trustfly_EsnWeightSnapshot> learner(ours, tf::dds::topic_spec("esn_weights"), weights_qos());
  tf::dds::Writer<trustfly_EsnWeightSnapshot> forger(theirs, tf::dds::topic_spec("esn_weights"), weights_qos());
  tf::controller::SnapshotReceiver receiver(ours, weights_qos(), kFeatures, kOutputs);
  ASSERT_TRUE(learner.wait_for_readers(1, 10s));
  ASSERT_TRUE(forger.wait_for_readers(1, 10s));
  receiver.adopt(guid_of(ours));
  const double* storage = receiver.storage();

  std::vector<std::uint64_t> delivered;
  std::vector<SnapshotDecision> refused;
  delivered.reserve(16);  // the test's own bookkeeping allocates nothing in the measured take
  refused.reserve(16);
  auto take = [&] {
    return receiver.take_each(
        [&](const tf::esn::SnapshotView& v, const tf::bridge::SnapshotStats&) {
          delivered.push_back(v.version);
          EXPECT_EQ(v.weights_rowmajor.data(), storage);
          EXPECT_EQ(v.weights_rowmajor.size(), kFeatures * kOutputs);
        },
        [&](SnapshotDecision d) { refused.push_back(d); });
  };
  take();  // classifies both writers (one discovery look-up each)

  std::vector<double> w(kFeatures * kOutputs, 0.25), negated(kFeatures * kOutputs, -0.25);
  // The forger first, stamped an hour ahead: never delivered, counted, and it must not
  // make the learner's later snapshots look older.
  const std::int64_t in_an_hour_ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch() + 1h)
          .count();
  for (std::uint64_t v = 1000; v < 1010; ++v) forger.write(snapshot(negated, v), in_an_hour_ns);
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(take(), 0u);
  EXPECT_EQ(receiver.foreign(), 10u);

  // Each of the learner's samples taken on its own, allocation-free.
  std::vector<double> longer(4 * kFeatures * kOutputs, 0.25), shorter(kFeatures * kOutputs - 6, 0.25);
  auto write_and_take = [&](const trustfly_EsnWeightSnapshot& m) {
    learner.write(m);
    EXPECT_TRUE(receiver.reader().wait(5s));
    const auto counts = tf::testing::heap::count_allocations([&] { take(); });
    EXPECT_EQ(counts.news + counts.mallocs, 0) << "version " << m.version;
  };
  write_and_take(snapshot(w, 1));
  write_and_take(snapshot(longer, 2));
  write_and_take(snapshot(shorter, 3, kFeatures - 1));
  write_and_take(snapshot(w, 4));
  EXPECT_EQ(delivered, (std::vector<std::uint64_t>{1, 4}));
  EXPECT_EQ(refused, (std::vector<SnapshotDecision>{SnapshotDecision::kOversize, SnapshotDecision::kWrongDimensions}));
  EXPECT_EQ(receiver.foreign(), 10u);
  EXPECT_EQ(receiver.storage(), storage);
}

TEST(LearnerAdoption, AdoptsTheFirstLearnerCountsOtherClaimsAndMovesOnWhenItFinishes) {
  const auto domain = tf::testing::test_domain_id(72);
  tf::dds::Participant controller({domain, {}});
  tf::dds::Participant first({domain, {}});
  tf::dds::Participant second({domain, {}});
  tf::controller::LearnerAdoption adoption(controller, 1);
  tf::dds::Writer<trustfly_ServiceHeartbeat> a(first, tf::dds::topic_spec("heartbeat"));
  tf::dds::Writer<trustfly_ServiceHeartbeat> b(second, tf::dds::topic_spec("heartbeat"));
  ASSERT_TRUE(a.wait_for_readers(1, 10s));
  ASSERT_TRUE(b.wait_for_readers(1, 10s));
  auto beat = [](const char* service, std::uint32_t vehicle, trustfly_ServiceState state) {
    trustfly_ServiceHeartbeat h{};
    h.vehicle_id = vehicle;
    std::snprintf(h.service_name, sizeof h.service_name, "%s", service);
    h.state = state;
    return h;
  };
  auto settle = [&] {
    std::this_thread::sleep_for(100ms);
    return adoption.poll();
  };
  // Not a learner, or another vehicle's: ignored.
  a.write(beat("plant", 1, trustfly_SERVICE_STATE_RUNNING));
  a.write(beat("learner", 2, trustfly_SERVICE_STATE_RUNNING));
  EXPECT_FALSE(settle());
  EXPECT_FALSE(adoption.learner().has_value());
  a.write(beat("learner", 1, trustfly_SERVICE_STATE_READY));
  EXPECT_TRUE(settle());
  ASSERT_TRUE(adoption.learner().has_value());
  EXPECT_TRUE(adoption.learner()->same_participant(guid_of(first)));
  // Two claims in a row, taken together: both counted.
  b.write(beat("learner", 1, trustfly_SERVICE_STATE_RUNNING));
  b.write(beat("learner", 1, trustfly_SERVICE_STATE_RUNNING));
  EXPECT_FALSE(settle());
  EXPECT_EQ(adoption.foreign_claims(), 2u);
  EXPECT_TRUE(adoption.learner()->same_participant(guid_of(first)));
  a.write(beat("learner", 1, trustfly_SERVICE_STATE_FINISHED));
  EXPECT_TRUE(settle());
  EXPECT_FALSE(adoption.learner().has_value());
  b.write(beat("learner", 1, trustfly_SERVICE_STATE_RUNNING));
  EXPECT_TRUE(settle());
  ASSERT_TRUE(adoption.learner().has_value());
  EXPECT_TRUE(adoption.learner()->same_participant(guid_of(second)));
}

TEST(WireRefusals, CountsCycloneReportsOfOversizeAndUndecodableSamplesPerTopic) {
  const auto before = tf::dds::wire_refusals::on_topic("trustfly/learner/esn_weights");
  const auto hb_before = tf::dds::wire_refusals::on_topic("trustfly/service/heartbeat");
  EXPECT_TRUE(tf::dds::wire_refusals::count_message(
      "1734790000.123456 [0] recvUC: dropping oversize (16000104 > 65536) sample 7 from remote writer "
      "1102a8c3:5c9e:1:1102 trustfly/learner/esn_weights/trustfly::EsnWeightSnapshot"));
  EXPECT_TRUE(tf::dds::wire_refusals::count_message(
      "data(application, vendor 1.16): 1102a8c3:5c9e:1:1303 #12: deserialization "
      "trustfly/service/heartbeat/trustfly::ServiceHeartbeat failed (for reasons unknown)"));
  EXPECT_FALSE(tf::dds::wire_refusals::count_message("malformed packet received from vendor 1.16 state parse:..."));
  EXPECT_EQ(tf::dds::wire_refusals::on_topic("trustfly/learner/esn_weights").oversize, before.oversize + 1);
  EXPECT_EQ(tf::dds::wire_refusals::on_topic("trustfly/service/heartbeat").malformed, hb_before.malformed + 1);
  EXPECT_STREQ(tf::dds::wire_refusals::last(), "malformed sample on trustfly/service/heartbeat");
}
