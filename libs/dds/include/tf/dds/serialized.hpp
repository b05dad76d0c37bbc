#pragma once
// One received sample as the serialized CDR Cyclone holds, before anything is decoded:
// for a reader that checks a sample's fixed fields from its bytes and decodes only what
// passes, into storage of its own (the controller's weight snapshots).
#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>

#include <algorithm>
#include <cstddef>
#include <span>

#include "tf/dds/endpoint.hpp"

namespace tf::dds {

class SerializedSample {
 public:
  SerializedSample(const SerializedSample&) = delete;
  SerializedSample& operator=(const SerializedSample&) = delete;
  ~SerializedSample() { ddsi_serdata_unref(serdata_); }

  /// Bytes of the serialized sample (encapsulation header included).
  std::size_t size() const { return ddsi_serdata_size(serdata_); }
  /// Copies the first min(size(), out.size()) bytes; returns how many.
  std::size_t copy_prefix(std::span<std::byte> out) const {
    const std::size_t n = std::min(size(), out.size());
    ddsi_serdata_to_ser(serdata_, 0, n, out.data());
    return n;
  }
  /// Decodes into `sample`, whose sequences keep their buffers when large enough.
  template <class T>
  bool decode_into(T& sample) const {
    return ddsi_serdata_to_sample(serdata_, &sample, nullptr, nullptr);
  }

 private:
  explicit SerializedSample(ddsi_serdata* serdata) : serdata_(serdata) {}
  ddsi_serdata* serdata_;
  template <class F>
  friend bool take_serialized(const EndpointBase& reader, F&& f);
};

/// Takes the oldest sample of `reader` (valid or not) and calls
/// f(const SerializedSample&, const dds_sample_info_t&); false when there was none.
/// Allocation-free.
template <class F>
bool take_serialized(const EndpointBase& reader, F&& f) {
  ddsi_serdata* serdata = nullptr;
  dds_sample_info_t info;
  const dds_return_t n = dds_takecdr(reader.handle(), &serdata, 1, &info, DDS_ANY_STATE);
  if (n < 0) check(n, "taking a sample of '" + std::string(reader.spec().name) + "'");  // allocates only then
  if (n <= 0) return false;
  const SerializedSample sample(serdata);
  f(sample, info);
  return true;
}

}  // namespace tf::dds
