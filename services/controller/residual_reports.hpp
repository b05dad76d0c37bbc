#pragma once
// The learner's residual reports (trustfly/learner/residual), from the adopted learner
// only: they tell a synchronous controller what to wait for (the step it answered and
// the snapshot version it announced) and a real-time one whether the learner keeps up
// (LearnerLink), so a report of another participant could stall the controller (a
// version that never comes) or make a dead learner look alive. Reports of other writers
// are dropped by the AdoptedWriters filter, or when taken, and counted; until a learner
// is adopted, reports wait in the reader's history.
#include <cstdint>

#include "adopted_writers.hpp"
#include "tf/dds/endpoint.hpp"

namespace tf::controller {

class ResidualReports {
 public:
  ResidualReports(const dds::Participant& participant, const dds::QosOverrides& qos)
      : filter_(writers_.filter()), reader_(participant, dds::topic_spec("residual_estimate"), qos, &filter_) {}
  ResidualReports(const ResidualReports&) = delete;
  ResidualReports& operator=(const ResidualReports&) = delete;

  void adopt(const std::optional<dds::Guid>& learner) { writers_.adopt(learner); }

  /// Calls f(const trustfly_ResidualEstimate&, const dds_sample_info_t&) for each report
  /// of the adopted learner; returns how many.
  template <class F>
  std::size_t take_each(F&& f) {
    if (!writers_.adopted()) return 0;
    writers_.refresh(reader_.handle());
    std::size_t delivered = 0;
    reader_.take_each([&](const trustfly_ResidualEstimate& r, const dds_sample_info_t& info) {
      if (writers_.classify(reader_.handle(), info.publication_handle) != AdoptedWriters::Verdict::kGenuine) {
        ++foreign_taken_;
        return;
      }
      f(r, info);
      ++delivered;
    });
    return delivered;
  }

  /// Reports of other writers, dropped by the filter or when taken.
  std::uint64_t foreign() const { return writers_.filtered() + foreign_taken_; }

  dds::Reader<trustfly_ResidualEstimate>& reader() { return reader_; }

 private:
  AdoptedWriters writers_;  // read by the filter: declared before the reader
  dds_topic_filter filter_;
  dds::Reader<trustfly_ResidualEstimate> reader_;
  std::uint64_t foreign_taken_ = 0;
};

}  // namespace tf::controller
