// xcdr2-attacker: publishes crafted big-endian XCDR2 samples (encapsulation 00 06) on a
// trustfly topic, under the topic's own type name, as raw bytes (tests only).
//
// Cyclone 0.10.2's normaliser checks an XCDR2 8-byte value (4-byte aligned there) for 4
// bytes and a sequence of n of them for 4n bytes, yet byte-swaps and steps over 8 and 8n
// (docs/trust.md, "Truncated XCDR2 doubles"). Three shapes:
//   state     a VehicleState cut 4 bytes into mass_kg: a reader's library swaps 4 bytes
//             past its receive buffer;
//   snapshot  an EsnWeightSnapshot whose weight sequence claims n doubles in 4n bytes:
//             it swaps 4n bytes past the buffer;
//   command   an ActuatorCommand cut 16 bytes into its 4 rotor speeds (at the plant):
//             it swaps 16 bytes past the buffer.
// The bytes must reach the wire unchanged: a writer of the real type would normalise them
// (tf::dds::RawWriter converts through the topic's type), so this program registers a
// type of its own that only hands out its bytes (the same idea as libs/dds/src/raw.cpp).
#include <dds/dds.h>
#include <dds/ddsi/ddsi_cdrstream.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <dds/ddsi/ddsi_sertype.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "tf/dds/participant.hpp"
#include "tf/dds/qos.hpp"
#include "tf/dds/topic_table.hpp"
#include "tf/dds/types.hpp"

namespace {

struct BytesSerdata {
  ddsi_serdata base;
  std::vector<unsigned char> bytes;
};

const BytesSerdata* bytes_of(const ddsi_serdata* d) { return reinterpret_cast<const BytesSerdata*>(d); }

const ddsi_serdata_ops kBytesSerdataOps = [] {
  ddsi_serdata_ops ops{};
  ops.eqkey = [](const ddsi_serdata* a, const ddsi_serdata* b) { return a == b; };
  ops.get_size = [](const ddsi_serdata* d) { return static_cast<uint32_t>(bytes_of(d)->bytes.size()); };
  ops.to_ser = [](const ddsi_serdata* d, size_t off, size_t sz, void* buf) {
    std::memcpy(buf, bytes_of(d)->bytes.data() + off, sz);
  };
  ops.to_ser_ref = [](const ddsi_serdata* d, size_t off, size_t sz, ddsrt_iovec_t* ref) {
    auto* self = const_cast<BytesSerdata*>(bytes_of(d));
    ref->iov_base = self->bytes.data() + off;
    ref->iov_len = static_cast<ddsrt_iov_len_t>(sz);
    return ddsi_serdata_ref(&self->base);
  };
  ops.to_ser_unref = [](ddsi_serdata* d, const ddsrt_iovec_t*) { ddsi_serdata_unref(d); };
  ops.to_sample = [](const ddsi_serdata*, void*, void**, void*) { return false; };
  // The writer's instance map keeps an untyped key-only copy; every sample is its own
  // instance here (eqkey is identity), which is all a short attack needs.
  ops.to_untyped = [](const ddsi_serdata* d) -> ddsi_serdata* {
    auto* key = new BytesSerdata{};
    ddsi_serdata_init(&key->base, d->type, SDK_KEY);
    key->base.type = nullptr;
    key->base.hash = d->hash;
    return &key->base;
  };
  ops.free = [](ddsi_serdata* d) { delete reinterpret_cast<BytesSerdata*>(d); };
  ops.print = [](const ddsi_sertype*, const ddsi_serdata*, char* buf, size_t size) {
    return static_cast<size_t>(std::snprintf(buf, size, "(crafted cdr)"));
  };
  ops.get_keyhash = [](const ddsi_serdata*, ddsi_keyhash* kh, bool) { std::memset(kh, 0, sizeof *kh); };
  return ops;
}();

const ddsi_sertype_ops kBytesSertypeOps = [] {
  ddsi_sertype_ops ops{};
  ops.version = ddsi_sertype_v0;
  ops.free = [](ddsi_sertype* t) {
    ddsi_sertype_fini(t);
    delete t;
  };
  ops.zero_samples = [](const ddsi_sertype*, void*, size_t) {};
  ops.realloc_samples = [](void**, const ddsi_sertype*, void*, size_t, size_t) {};
  ops.free_samples = [](const ddsi_sertype*, void**, size_t, dds_free_op_t) {};
  ops.equal = [](const ddsi_sertype* a, const ddsi_sertype* b) { return a == b; };
  ops.hash = [](const ddsi_sertype*) { return 0u; };
  return ops;
}();

// Big-endian XCDR2 (or XCDR1) of a sample, payload only (no encapsulation header).
std::vector<unsigned char> encode_xcdr2_be(const dds_topic_descriptor_t& descriptor, const void* sample,
                                           std::uint32_t xcdr_version = CDR_ENC_VERSION_2) {
  dds_ostreamBE_t os;
  dds_ostreamBE_init(&os, 0, xcdr_version);
  if (dds_stream_writeBE(&os, static_cast<const char*>(sample), descriptor.m_ops) == nullptr)
    throw std::runtime_error("cannot serialise the sample");
  std::vector<unsigned char> payload(os.x.m_buffer, os.x.m_buffer + os.x.m_index);
  dds_ostreamBE_fini(&os);
  return payload;
}

// Header 00 06 (XCDR2, big endian; 00 00 for XCDR1), the options' low bits counting the
// padding appended.
std::vector<unsigned char> with_header(std::vector<unsigned char> payload, unsigned char identifier = 0x06) {
  const std::size_t padding = (4 - payload.size() % 4) % 4;
  std::vector<unsigned char> cdr(4 + payload.size() + padding, 0);
  cdr[1] = identifier;
  cdr[3] = static_cast<unsigned char>(padding);
  std::memcpy(cdr.data() + 4, payload.data(), payload.size());
  return cdr;
}

// What a well-behaved big-endian writer would send (--form intact, intact-xcdr1): the
// guard must let both through.
std::vector<unsigned char> intact_state(std::uint32_t vehicle, bool xcdr1) {
  trustfly_VehicleState s{};
  s.vehicle_id = vehicle;
  s.step = 7;
  s.mass_kg = 1.25;
  return with_header(encode_xcdr2_be(trustfly_VehicleState_desc, &s, xcdr1 ? CDR_ENC_VERSION_1 : CDR_ENC_VERSION_2),
                     xcdr1 ? 0x00 : 0x06);
}

std::vector<unsigned char> crafted_state(std::uint32_t vehicle) {
  trustfly_VehicleState s{};
  s.vehicle_id = vehicle;
  s.mass_kg = 1.0;
  std::vector<unsigned char> payload = encode_xcdr2_be(trustfly_VehicleState_desc, &s);
  // ... mass_kg (8 bytes, 4-aligned) then on_ground (1 byte): keep 4 bytes of mass_kg.
  payload.resize(payload.size() - 1 - 4);
  return with_header(std::move(payload));
}

std::vector<unsigned char> crafted_command(std::uint32_t vehicle) {
  trustfly_ActuatorCommand c{};
  c.vehicle_id = vehicle;
  c.thrust_N = 1.0;
  std::vector<unsigned char> payload = encode_xcdr2_be(trustfly_ActuatorCommand_desc, &c);
  // ... rotor_speed_cmd_radps (4 doubles, 4-aligned), mode (4), controller_id (length 4,
  // NUL): keep 16 bytes of the rotor speeds, which the normaliser checks for 4 doubles.
  const std::size_t tail = 4 * 8 + 4 + 4 + 1;
  payload.resize(payload.size() - tail + 16);
  return with_header(std::move(payload));
}

std::vector<unsigned char> crafted_snapshot(std::uint32_t vehicle, std::uint32_t weights) {
  std::vector<double> w(weights, 0.0);
  trustfly_EsnWeightSnapshot s{};
  s.vehicle_id = vehicle;
  s.version = 1u << 30;
  s.feature_count = weights / 6;
  s.output_count = 6;
  s.readout_weights_rowmajor._length = weights;
  s.readout_weights_rowmajor._maximum = weights;
  s.readout_weights_rowmajor._buffer = w.data();
  std::vector<unsigned char> payload = encode_xcdr2_be(trustfly_EsnWeightSnapshot_desc, &s);
  // After the weights: window_samples (4) and three doubles (3 x 8, 4-aligned in XCDR2).
  const std::size_t tail = 4 + 3 * 8;
  const std::size_t elements_at = payload.size() - tail - 8 * std::size_t{weights};
  std::uint32_t length_be = 0;
  std::memcpy(&length_be, payload.data() + elements_at - 4, 4);
  if (__builtin_bswap32(length_be) != weights) throw std::logic_error("snapshot layout is not the expected one");
  payload.resize(elements_at + 4 * std::size_t{weights});  // n doubles claimed, 4n bytes sent
  return with_header(std::move(payload));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"xcdr2-attacker: publishes truncated big-endian XCDR2 samples (tests only)"};
  std::uint32_t domain = 0, vehicle = 0, weights = 4096;
  std::string shape = "snapshot";
  int count = 50;
  double every_s = 0.1, match_timeout_s = 60.0;
  std::uint32_t readers = 1;
  app.add_option("--domain", domain)->required();
  app.add_option("--shape", shape, "state | snapshot | command")->check(CLI::IsMember({"state", "snapshot", "command"}));
  app.add_option("--vehicle", vehicle);
  app.add_option("--weights", weights, "snapshot: doubles the sequence claims")->check(CLI::Range(6u, 1u << 20));
  app.add_option("--count", count, "samples to send")->check(CLI::Range(1, 1 << 20));
  app.add_option("--every-s", every_s, "wall time between samples")->check(CLI::NonNegativeNumber);
  app.add_option("--match-timeout-s", match_timeout_s, "wait this long for the readers, then fail");
  app.add_option("--readers", readers, "readers to wait for before sending")->check(CLI::Range(1u, 64u));
  std::string form = "truncated";
  app.add_option("--form", form, "state: truncated (the attack) | intact | intact-xcdr1 (valid big-endian samples)")
      ->check(CLI::IsMember({"truncated", "intact", "intact-xcdr1"}));
  std::string dump;
  app.add_option("--dump", dump, "write the crafted sample (header + payload) to this file and exit, no DDS");
  CLI11_PARSE(app, argc, argv);

  const tf::dds::TopicSpec& spec = tf::dds::topic_spec(shape == "state"     ? "state_measured"
                                                       : shape == "command" ? "actuator_command"
                                                                            : "esn_weights");
  if (form != "truncated" && shape != "state") {
    std::fprintf(stderr, "xcdr2-attacker: --form %s is for --shape state\n", form.c_str());
    return 1;
  }
  const std::vector<unsigned char> cdr = shape == "snapshot"   ? crafted_snapshot(vehicle, weights)
                                         : shape == "command"  ? crafted_command(vehicle)
                                         : form == "truncated" ? crafted_state(vehicle)
                                                               : intact_state(vehicle, form == "intact-xcdr1");

  if (!dump.empty()) {
    std::FILE* out = std::fopen(dump.c_str(), "wb");
    if (out == nullptr || std::fwrite(cdr.data(), 1, cdr.size(), out) != cdr.size() || std::fclose(out) != 0) {
      std::fprintf(stderr, "xcdr2-attacker: cannot write %s\n", dump.c_str());
      return 1;
    }
    return 0;
  }

  tf::dds::Participant participant({domain, {}});
  auto* type = new ddsi_sertype{};
  const std::string type_name(spec.type_name);
  ddsi_sertype_init(type, type_name.c_str(), &kBytesSertypeOps, &kBytesSerdataOps, false);
  ddsi_sertype* used = type;
  const std::string topic_name(spec.name);
  const dds_entity_t topic = dds_create_topic_sertype(participant.handle(), topic_name.c_str(), &used, nullptr,
                                                      nullptr, nullptr);
  if (topic < 0) {
    std::fprintf(stderr, "xcdr2-attacker: creating topic %s: %s\n", topic_name.c_str(), dds_strretcode(topic));
    return 1;
  }
  tf::dds::QosOverrides offered;
  offered.deadline = std::chrono::nanoseconds(0);
  if (shape != "snapshot") {  // what a lockstep reader asks for: every sample, late-joiner history
    offered.history_depth = 0;
    offered.late_joiner_depth = 64;
  }
  const tf::dds::Qos qos = tf::dds::make_qos(spec, offered);
  const dds_entity_t writer = dds_create_writer(participant.handle(), topic, qos.get(), nullptr);
  if (writer < 0) {
    std::fprintf(stderr, "xcdr2-attacker: creating writer: %s\n", dds_strretcode(writer));
    return 1;
  }
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::duration<double>(match_timeout_s);
  dds_publication_matched_status_t matched{};
  while (dds_get_publication_matched_status(writer, &matched) == DDS_RETCODE_OK && matched.current_count < readers) {
    if (std::chrono::steady_clock::now() > give_up) {
      std::fprintf(stderr, "xcdr2-attacker: %u of %u readers on %s\n", matched.current_count, readers,
                   topic_name.c_str());
      return 2;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  int sent = 0;
  for (int i = 0; i < count; ++i) {
    auto* d = new BytesSerdata{};
    ddsi_serdata_init(&d->base, used, SDK_DATA);
    d->bytes = cdr;
    d->base.statusinfo = 0;
    d->base.hash = static_cast<uint32_t>(i);
    if (dds_writecdr(writer, &d->base) == DDS_RETCODE_OK) ++sent;
    std::this_thread::sleep_for(std::chrono::duration<double>(every_s));
  }
  dds_wait_for_acks(writer, DDS_SECS(5));
  std::printf("sent %d %s samples of %zu bytes (encapsulation 00 06) to %u reader(s) on %s\n", sent, shape.c_str(),
              cdr.size(), matched.current_count, topic_name.c_str());
  return sent == count ? 0 : 3;
}
