#include "tf/dds/raw.hpp"

#include <dds/ddsi/ddsi_serdata.h>
#include <dds/ddsi/ddsi_sertype.h>

#include <cstring>
#include <new>
#include <string>

namespace tf::dds {
namespace {

const dds_topic_descriptor_t* table_descriptor(const TopicSpec& spec) {
  const dds_topic_descriptor_t* descriptor = descriptor_for_type(spec.type_name);
  if (descriptor == nullptr) {
    throw std::invalid_argument("topic '" + std::string(spec.name) + "': type " +
                                std::string(spec.type_name) + " is not in idl/trustfly.idl");
  }
  return descriptor;
}

// --- An opaque serdata: bytes we already have, handed to dds_writecdr. -----------------
// Cyclone 0.10.2 has no public way to fetch a topic's own sertype, but dds_writecdr
// accepts a serdata of any sertype and converts it to the writer's type through
// to_ser/from_ser (the same path that moves data between domains). So our serdata only
// needs to know its size and hand out its bytes; everything else is never called.
struct OpaqueSerdata {
  ddsi_serdata base;
  std::vector<unsigned char> bytes;
};

uint32_t opaque_get_size(const ddsi_serdata* d) {
  return static_cast<uint32_t>(reinterpret_cast<const OpaqueSerdata*>(d)->bytes.size());
}
bool opaque_eqkey(const ddsi_serdata*, const ddsi_serdata*) { return false; }
void opaque_free(ddsi_serdata* d) { delete reinterpret_cast<OpaqueSerdata*>(d); }
void opaque_to_ser(const ddsi_serdata* d, size_t off, size_t sz, void* buf) {
  std::memcpy(buf, reinterpret_cast<const OpaqueSerdata*>(d)->bytes.data() + off, sz);
}
ddsi_serdata* opaque_to_ser_ref(const ddsi_serdata* d, size_t off, size_t sz, ddsrt_iovec_t* ref) {
  auto* self = const_cast<OpaqueSerdata*>(reinterpret_cast<const OpaqueSerdata*>(d));
  ref->iov_base = self->bytes.data() + off;
  ref->iov_len = static_cast<ddsrt_iov_len_t>(sz);
  return ddsi_serdata_ref(&self->base);
}
void opaque_to_ser_unref(ddsi_serdata* d, const ddsrt_iovec_t*) { ddsi_serdata_unref(d); }
bool opaque_to_sample(const ddsi_serdata*, void*, void**, void*) { return false; }
ddsi_serdata* opaque_to_untyped(const ddsi_serdata*) { return nullptr; }
size_t opaque_print(const ddsi_sertype*, const ddsi_serdata*, char* buf, size_t size) {
  return static_cast<size_t>(std::snprintf(buf, size, "(raw cdr)"));
}
void opaque_get_keyhash(const ddsi_serdata*, ddsi_keyhash* kh, bool) {
  std::memset(kh, 0, sizeof *kh);
}

const ddsi_serdata_ops kOpaqueSerdataOps = [] {
  ddsi_serdata_ops ops{};
  ops.eqkey = opaque_eqkey;
  ops.get_size = opaque_get_size;
  ops.to_ser = opaque_to_ser;
  ops.to_ser_ref = opaque_to_ser_ref;
  ops.to_ser_unref = opaque_to_ser_unref;
  ops.to_sample = opaque_to_sample;
  ops.to_untyped = opaque_to_untyped;
  ops.free = opaque_free;
  ops.print = opaque_print;
  ops.get_keyhash = opaque_get_keyhash;
  return ops;
}();

void opaque_sertype_free(ddsi_sertype* t) { ddsi_sertype_fini(t); }
void opaque_zero_samples(const ddsi_sertype*, void*, size_t) {}
void opaque_realloc_samples(void**, const ddsi_sertype*, void*, size_t, size_t) {}
void opaque_free_samples(const ddsi_sertype*, void**, size_t, dds_free_op_t) {}
bool opaque_equal(const ddsi_sertype* a, const ddsi_sertype* b) { return a == b; }
uint32_t opaque_hash(const ddsi_sertype*) { return 0; }

const ddsi_sertype_ops kOpaqueSertypeOps = [] {
  ddsi_sertype_ops ops{};
  ops.version = ddsi_sertype_v0;
  ops.free = opaque_sertype_free;
  ops.zero_samples = opaque_zero_samples;
  ops.realloc_samples = opaque_realloc_samples;
  ops.free_samples = opaque_free_samples;
  ops.equal = opaque_equal;
  ops.hash = opaque_hash;
  return ops;
}();

// One opaque sertype per process; it is never registered with a topic.
ddsi_sertype* opaque_sertype() {
  static ddsi_sertype* type = [] {
    auto* t = new ddsi_sertype{};
    ddsi_sertype_init(t, "trustfly::raw_cdr", &kOpaqueSertypeOps, &kOpaqueSerdataOps, false);
    return t;
  }();
  return type;
}

}  // namespace

RawReader::RawReader(const Participant& participant, const TopicSpec& spec, const QosOverrides& overrides)
    : EndpointBase(participant, spec, table_descriptor(spec)) {
  const Qos qos = make_reader_qos(spec, overrides);
  endpoint_ = Entity(check(dds_create_reader(participant.handle(), topic_.handle(), qos.get(), nullptr),
                           what("creating raw reader")));
  watch_compatibility(false);
  waitset_ = Entity(check(dds_create_waitset(participant.handle()), what("creating waitset")));
  condition_ = Entity(check(dds_create_readcondition(handle(), DDS_ANY_STATE), what("creating read condition")));
  check(dds_waitset_attach(waitset_.handle(), condition_.handle(), 0), what("attaching read condition"));
}

RawReader::~RawReader() {
  if (waitset_ && condition_) dds_waitset_detach(waitset_.handle(), condition_.handle());
}

bool RawReader::wait(std::chrono::nanoseconds timeout) const {
  const dds_return_t rc = dds_waitset_wait(waitset_.handle(), nullptr, 0, timeout.count());
  check(rc, what("waiting for data"));
  return rc > 0;
}

void RawReader::serialize(const ddsi_serdata* serdata, std::vector<std::byte>& out) {
  const uint32_t size = ddsi_serdata_size(serdata);
  out.resize(size);
  ddsi_serdata_to_ser(serdata, 0, size, out.data());
}

dds_sample_lost_status_t RawReader::sample_lost_status() const {
  dds_sample_lost_status_t s{};
  check(dds_get_sample_lost_status(handle(), &s), what("reading sample-lost status"));
  return s;
}

dds_subscription_matched_status_t RawReader::matched_status() const {
  dds_subscription_matched_status_t s{};
  check(dds_get_subscription_matched_status(handle(), &s), what("reading matched status"));
  return s;
}

RawWriter::RawWriter(const Participant& participant, const TopicSpec& spec, const QosOverrides& overrides)
    : EndpointBase(participant, spec, table_descriptor(spec)) {
  const Qos qos = make_qos(spec, overrides);
  endpoint_ = Entity(check(dds_create_writer(participant.handle(), topic_.handle(), qos.get(), nullptr),
                           what("creating raw writer")));
  watch_compatibility(true);
}

void RawWriter::write(std::span<const std::byte> cdr, std::int64_t source_timestamp_ns) {
  if (cdr.size() < 4) {
    throw std::invalid_argument(what("raw write") + ": " + std::to_string(cdr.size()) +
                                " bytes is shorter than the 4-byte CDR encapsulation header");
  }
  auto* d = new OpaqueSerdata{};
  ddsi_serdata_init(&d->base, opaque_sertype(), SDK_DATA);
  d->bytes.assign(reinterpret_cast<const unsigned char*>(cdr.data()),
                  reinterpret_cast<const unsigned char*>(cdr.data()) + cdr.size());
  d->base.timestamp.v = source_timestamp_ns;
  d->base.statusinfo = 0;
  // dds_forwardcdr keeps our timestamp (dds_writecdr would overwrite it with now) and
  // takes over the reference.
  check(dds_forwardcdr(handle(), &d->base), what("writing raw CDR"));
}

bool RawWriter::wait_for_readers(std::uint32_t count, std::chrono::nanoseconds timeout) const {
  return wait_for_status(participant_, handle(), DDS_PUBLICATION_MATCHED_STATUS, timeout, [&] {
    dds_publication_matched_status_t s{};
    check(dds_get_publication_matched_status(handle(), &s), what("reading matched status"));
    return s.current_count >= count;
  });
}

}  // namespace tf::dds
