#pragma once
// Raw-CDR access for the logger and replay: samples as the bytes on the wire (with
// their 4-byte encapsulation header), without decoding them.
#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "tf/dds/endpoint.hpp"

namespace tf::dds {

struct RawSample {
  std::span<const std::byte> cdr;     ///< encapsulation header + payload
  std::int64_t source_timestamp_ns;   ///< writer's timestamp
  dds_instance_handle_t publication_handle;  ///< which writer sent it
};

/// Reads a table topic as raw CDR. The type comes from the table row.
class RawReader : public EndpointBase {
 public:
  RawReader(const Participant& participant, const TopicSpec& spec, const QosOverrides& overrides = {});
  ~RawReader();

  bool wait(std::chrono::nanoseconds timeout) const;

  /// Takes up to max_samples, calling f(const RawSample&) for each sample with data.
  template <class F>
  std::size_t take_each(F&& f, std::uint32_t max_samples = 256) {
    constexpr std::uint32_t kBatch = 64;
    ddsi_serdata* serdata[kBatch];
    dds_sample_info_t infos[kBatch];
    std::size_t delivered = 0;
    while (max_samples > 0) {
      const std::uint32_t want = max_samples < kBatch ? max_samples : kBatch;
      const dds_return_t n = check(dds_takecdr(handle(), serdata, want, infos, DDS_ANY_STATE),
                                   what("taking raw CDR"));
      for (dds_return_t i = 0; i < n; ++i) {
        if (infos[i].valid_data) {
          serialize(serdata[i], scratch_);
          f(RawSample{scratch_, infos[i].source_timestamp, infos[i].publication_handle});
          ++delivered;
        }
        ddsi_serdata_unref(serdata[i]);
      }
      if (static_cast<std::uint32_t>(n) < want) break;
      max_samples -= static_cast<std::uint32_t>(n);
    }
    return delivered;
  }

  dds_sample_lost_status_t sample_lost_status() const;
  dds_subscription_matched_status_t matched_status() const;

 private:
  static void serialize(const ddsi_serdata* serdata, std::vector<std::byte>& out);
  Entity waitset_;
  Entity condition_;
  std::vector<std::byte> scratch_;
};

/// Publishes raw CDR bytes on a table topic (e.g. replayed from a log).
class RawWriter : public EndpointBase {
 public:
  RawWriter(const Participant& participant, const TopicSpec& spec, const QosOverrides& overrides = {});

  /// `cdr` must start with the 4-byte encapsulation header of the topic's type.
  void write(std::span<const std::byte> cdr, std::int64_t source_timestamp_ns);

  bool wait_for_readers(std::uint32_t count, std::chrono::nanoseconds timeout) const;
};

}  // namespace tf::dds
