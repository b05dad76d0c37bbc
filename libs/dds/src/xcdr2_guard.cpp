#include "tf/dds/xcdr2_guard.hpp"

#include <dds/ddsi/ddsi_cdrstream.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <dds/ddsi/ddsi_serdata_default.h>
#include <dds/ddsi/ddsi_sertype.h>
#include <dds/ddsi/q_radmin.h>
#include <spdlog/spdlog.h>
#include <sys/mman.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "normaliser_slack.hpp"

namespace tf::dds::xcdr2_guard {
namespace {

// Cyclone's four serdata tables of a ddsi_sertype_default (keyed/keyless, XCDR1/XCDR2
// writers). Each one's own from_ser, kept before the table is patched: a wrapper calls
// the one of its table.
enum Table : std::size_t { kCdr, kCdrNoKey, kXcdr2, kXcdr2NoKey, kTables };

ddsi_serdata_ops* table(std::size_t t) {
  static const std::array<const ddsi_serdata_ops*, kTables> tables{&ddsi_serdata_ops_cdr, &ddsi_serdata_ops_cdr_nokey,
                                                                   &ddsi_serdata_ops_xcdr2, &ddsi_serdata_ops_xcdr2_nokey};
  // Cyclone declares them const; install() makes their page writable around the store.
  return const_cast<ddsi_serdata_ops*>(tables[t]);
}

struct Originals {
  ddsi_serdata_from_ser_t from_ser = nullptr;
  ddsi_serdata_from_ser_iov_t from_ser_iov = nullptr;
};
std::array<Originals, kTables> originals{};
std::atomic<bool> installed_flag{false};
std::atomic<std::uint64_t> refused_count{0};

constexpr std::uint64_t kLogEvery = 1000;

void log_refusal(const ddsi_sertype* type, const char* why, std::uint32_t payload_bytes, std::uint64_t n) {
  static std::mutex mutex;
  static std::set<std::string> named;  // types whose first refusal was logged
  const std::lock_guard lock(mutex);
  const bool first_of_type = named.insert(type->type_name).second;
  if (!first_of_type && n % kLogEvery != 0) return;
  spdlog::warn("refused an XCDR2 sample of {} before Cyclone's deserialiser: {} its {}-byte payload (Cyclone 0.10.2 "
               "would write past its receive buffer; docs/trust.md); {} refused so far in this process, logged for "
               "the first of each type and every {}th",
               type->type_name, why, payload_bytes, n, kLogEvery);
}

// Plain, delimited and parameter-list XCDR2 in either byte order: 00 06 .. 00 0b.
bool is_xcdr2(const unsigned char* header) { return header[0] == 0 && header[1] >= 0x06 && header[1] <= 0x0b; }

// Whether a serialised sample (encapsulation header + payload), received for the default
// sertype `type`, may be handed to Cyclone's deserialiser; `key_only` for a key-only
// (dispose/unregister) sample. Counts and logs a refusal.
bool acceptable(const ddsi_sertype* type, bool key_only, const unsigned char* cdr, std::uint32_t size);

template <std::size_t T>
ddsi_serdata* guarded_from_ser(const ddsi_sertype* type, ddsi_serdata_kind kind, const nn_rdata* fragchain,
                               std::size_t size) {
  // Cyclone's rule (serdata_default_from_ser_common): the first fragment holds the whole
  // encapsulation header.
  if (size >= 4 && size <= 0xfffffff0u && fragchain->maxp1 >= 4 &&
      is_xcdr2(NN_RMSG_PAYLOADOFF(fragchain->rmsg, NN_RDATA_PAYLOAD_OFF(fragchain)))) {
    // Reassembled as Cyclone does: fragments in order, each adding what lies past the
    // previous ones (offsets count from the header).
    std::vector<unsigned char> cdr(size);
    std::uint32_t off = 0;
    for (const nn_rdata* f = fragchain; f != nullptr; f = f->nextfrag) {
      if (f->maxp1 <= off || f->maxp1 > size || f->min > off) continue;
      const unsigned char* payload = NN_RMSG_PAYLOADOFF(f->rmsg, NN_RDATA_PAYLOAD_OFF(f));
      std::memcpy(cdr.data() + off, payload + (off - f->min), f->maxp1 - off);
      off = f->maxp1;
    }
    if (!acceptable(type, kind == SDK_KEY, cdr.data(), off)) return nullptr;
  }
  return originals[T].from_ser(type, kind, fragchain, size);
}

template <std::size_t T>
ddsi_serdata* guarded_from_ser_iov(const ddsi_sertype* type, ddsi_serdata_kind kind, ddsrt_msg_iovlen_t niov,
                                   const ddsrt_iovec_t* iov, std::size_t size) {
  if (niov >= 1 && iov[0].iov_len >= 4 && size <= 0xfffffff0u &&
      is_xcdr2(static_cast<const unsigned char*>(iov[0].iov_base))) {
    std::vector<unsigned char> cdr;
    cdr.reserve(size);
    for (ddsrt_msg_iovlen_t i = 0; i < niov; ++i) {
      const auto* p = static_cast<const unsigned char*>(iov[i].iov_base);
      cdr.insert(cdr.end(), p, p + iov[i].iov_len);
    }
    if (!acceptable(type, kind == SDK_KEY, cdr.data(), static_cast<std::uint32_t>(cdr.size()))) return nullptr;
  }
  return originals[T].from_ser_iov(type, kind, niov, iov, size);
}

template <std::size_t T>
void keep_and_replace() {
  originals[T] = {table(T)->from_ser, table(T)->from_ser_iov};
  // A receive thread that already runs (a participant made before install()) may pick up
  // a wrapper at once: it must find the original in place.
  std::atomic_thread_fence(std::memory_order_release);
  table(T)->from_ser = guarded_from_ser<T>;
  table(T)->from_ser_iov = guarded_from_ser_iov<T>;
}

// The protection of the mapping holding `address` (from /proc/self/maps), as mprotect
// flags; -1 if not found.
int protection_of(const void* address) {
  const auto at = reinterpret_cast<std::uintptr_t>(address);
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) {
    std::istringstream in(line);
    std::uintptr_t begin = 0, end = 0;
    char dash = 0;
    std::string perms;
    in >> std::hex >> begin >> dash >> end >> perms;
    if (at < begin || at >= end || perms.size() < 3) continue;
    return (perms[0] == 'r' ? PROT_READ : 0) | (perms[1] == 'w' ? PROT_WRITE : 0) | (perms[2] == 'x' ? PROT_EXEC : 0);
  }
  return -1;
}

// The pages spanning the four tables (they lie together in libddsc's relocated read-only
// data), made writable for the stores and given back their protection.
void patch_tables() {
  const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
  std::set<std::uintptr_t> pages;
  for (std::size_t t = 0; t < kTables; ++t) {
    const auto first = reinterpret_cast<std::uintptr_t>(table(t)) & ~(page - 1);
    const auto last = (reinterpret_cast<std::uintptr_t>(table(t)) + sizeof(ddsi_serdata_ops) - 1) & ~(page - 1);
    for (std::uintptr_t p = first; p <= last; p += page) pages.insert(p);
  }
  std::vector<std::pair<std::uintptr_t, int>> restore;
  for (const std::uintptr_t p : pages) {
    const int prot = protection_of(reinterpret_cast<const void*>(p));
    if (prot < 0) throw std::runtime_error("Cyclone's serdata tables are in no mapping of /proc/self/maps");
    if ((prot & PROT_WRITE) == 0 &&
        ::mprotect(reinterpret_cast<void*>(p), page, prot | PROT_WRITE) != 0)
      throw std::runtime_error(std::string("cannot make Cyclone's serdata tables writable: ") + std::strerror(errno));
    restore.emplace_back(p, prot);
  }
  keep_and_replace<kCdr>();
  keep_and_replace<kCdrNoKey>();
  keep_and_replace<kXcdr2>();
  keep_and_replace<kXcdr2NoKey>();
  for (const auto& [p, prot] : restore)
    if ((prot & PROT_WRITE) == 0) (void)::mprotect(reinterpret_cast<void*>(p), page, prot);
}

bool acceptable(const ddsi_sertype* type_common, bool key_only, const unsigned char* cdr, std::uint32_t size) {
  // Only Cyclone's default types use these tables.
  const auto* type = reinterpret_cast<const ddsi_sertype_default*>(type_common);
  if (size < 4 || !is_xcdr2(cdr)) return true;  // Cyclone refuses a short one itself; XCDR1 is checked right
  // As serdata_default_from_ser_common: the options' bit 1 says two bytes of padding end
  // the payload; a payload shorter than that Cyclone refuses without normalising.
  const std::uint32_t pad = cdr[3] & 2u;
  const std::uint32_t payload = size - 4;
  if (payload < pad) return true;
  const std::uint32_t n = payload - pad;
  // With the slack the overrun can reach (normaliser_slack.hpp; decode_cdr uses the same
  // and is fuzzed with guard bytes).
  std::vector<unsigned char> copy(normaliser_copy_bytes(n), 0);
  std::memcpy(copy.data(), cdr + 4, n);
  const bool little_endian = (cdr[1] & 1u) != 0;
  const bool swap = little_endian != (std::endian::native == std::endian::little);
  std::uint32_t actual = 0;
  const char* why = nullptr;
  if (!dds_stream_normalize(copy.data(), n, swap, CDR_ENC_VERSION_2, type, key_only, &actual))
    why = "it does not normalise within";  // Cyclone refuses it too, possibly after writing past the buffer
  else if (actual > n)
    why = "its members run past";
  if (why == nullptr) return true;
  const std::uint64_t count = refused_count.fetch_add(1, std::memory_order_relaxed) + 1;
  log_refusal(&type->c, why, n, count);
  return false;
}

}  // namespace

void install() {
  static std::once_flag once;
  std::call_once(once, [] {
    patch_tables();
    installed_flag.store(true, std::memory_order_release);
  });
}

bool installed() { return installed_flag.load(std::memory_order_acquire); }

std::uint64_t refused() { return refused_count.load(std::memory_order_relaxed); }

}  // namespace tf::dds::xcdr2_guard
