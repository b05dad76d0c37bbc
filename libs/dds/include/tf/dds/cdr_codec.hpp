#pragma once
// Encodes and decodes one sample of a trustfly topic type to and from the CDR bytes that
// go on the wire (4-byte encapsulation header + payload), without a participant. The
// logger records exactly these bytes; replay, `trustfly report`, `trustfly model train`
// and `trustfly sim --out` use this codec so that a log written by a distributed run and
// one written by an embedded run are the same bytes for the same samples.
//
// Decoding validates the payload against the type's serialiser program before reading
// it (Cyclone's normaliser), so a truncated or corrupted record is refused with a
// CdrError instead of being read past its end.
#include <dds/dds.h>

#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "tf/dds/types.hpp"

namespace tf::dds {

class CdrError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Type-erased core: `sample` points to a zero-initialised object of the descriptor's type;
/// on success it owns heap parts (sequences) that `free_sample_contents` releases.
void decode_cdr(const dds_topic_descriptor_t& descriptor, std::span<const std::byte> cdr, void* sample);
std::vector<std::byte> encode_cdr(const dds_topic_descriptor_t& descriptor, const void* sample);
void free_sample_contents(const dds_topic_descriptor_t& descriptor, void* sample);

/// A decoded sample that frees its sequences when it goes out of scope.
template <class T>
class DecodedSample {
 public:
  DecodedSample() = default;
  explicit DecodedSample(std::span<const std::byte> cdr) {
    decode_cdr(*TypeTraits<T>::descriptor(), cdr, &value_);
    owns_ = true;
  }
  DecodedSample(const DecodedSample&) = delete;
  DecodedSample& operator=(const DecodedSample&) = delete;
  DecodedSample(DecodedSample&& other) noexcept : value_(other.value_), owns_(std::exchange(other.owns_, false)) {
    other.value_ = T{};
  }
  DecodedSample& operator=(DecodedSample&& other) noexcept {
    if (this != &other) {
      release();
      value_ = other.value_;
      owns_ = std::exchange(other.owns_, false);
      other.value_ = T{};
    }
    return *this;
  }
  ~DecodedSample() { release(); }

  const T& get() const { return value_; }
  const T* operator->() const { return &value_; }

 private:
  void release() {
    if (owns_) free_sample_contents(*TypeTraits<T>::descriptor(), &value_);
    owns_ = false;
  }
  T value_{};
  bool owns_ = false;
};

template <class T>
DecodedSample<T> decode(std::span<const std::byte> cdr) {
  return DecodedSample<T>(cdr);
}

template <class T>
std::vector<std::byte> encode(const T& sample) {
  return encode_cdr(*TypeTraits<T>::descriptor(), &sample);
}

}  // namespace tf::dds
