// netfault: network faults on the packets of an NFQUEUE queue, the way `tc netem` makes
// them on an interface (loss, delay with jitter, reordering), plus a partition switched
// by signals. For kernels without sch_netem: the packets an iptables rule sends to the
// queue (e.g. `iptables -A OUTPUT -o veth0 -j NFQUEUE --queue-num 7 --queue-bypass`) are
// held in the kernel and given their verdicts here, each at its own time:
//   --loss P          drop each packet with probability P (0..1)
//   --delay-ms D      hold each packet D ms ...
//   --jitter-ms J     ... plus a uniform draw in [-J, +J] ms (at least 0): later packets
//                     may leave first
//   --reorder P       with probability P a packet leaves at once, overtaking the held ones
//                     (netem's `reorder`)
//   --clean-until-hup packets pass untouched until SIGHUP switches the faults above on
//   SIGUSR1 / SIGUSR2 partition on / off: every packet is dropped meanwhile
//   SIGINT / SIGTERM  release what is held, print the counts as one JSON line, exit 0
// Seeded (--seed): the same packet sequence gets the same fates. Test tool only.
#include <arpa/inet.h>
#include <linux/netfilter.h>
#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <queue>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

extern "C" {
#include <libnetfilter_queue/libnetfilter_queue.h>
}

namespace {

using Clock = std::chrono::steady_clock;

struct Options {
  std::uint16_t queue = 0;
  double loss = 0.0;
  double delay_ms = 0.0;
  double jitter_ms = 0.0;
  double reorder = 0.0;
  std::uint64_t seed = 1;
  bool clean_until_hup = false;
};

struct Held {
  Clock::time_point release_at;
  std::uint64_t arrival;  // order of arrival
  std::uint32_t packet_id;
  bool operator>(const Held& o) const {
    return release_at != o.release_at ? release_at > o.release_at : arrival > o.arrival;
  }
};

struct Counts {
  std::uint64_t packets = 0, lost = 0, partitioned = 0, delayed = 0, overtaking = 0, overtaken = 0;
};

volatile std::sig_atomic_t g_partition = 0;
volatile std::sig_atomic_t g_impaired = 1;
volatile std::sig_atomic_t g_stop = 0;

class Faults {
 public:
  explicit Faults(const Options& o) : o_(o), rng_(o.seed) {}

  void on_packet(nfq_q_handle* q, std::uint32_t id) {
    ++counts_.packets;
    const std::uint64_t arrival = next_arrival_++;
    if (g_partition) {
      ++counts_.partitioned;
      verdict(q, id, NF_DROP);
      return;
    }
    if (!g_impaired) {
      release(q, {Clock::now(), arrival, id});
      return;
    }
    if (unit_(rng_) < o_.loss) {
      ++counts_.lost;
      verdict(q, id, NF_DROP);
      return;
    }
    if (unit_(rng_) < o_.reorder) {
      if (!held_.empty()) ++counts_.overtaking;
      release(q, {Clock::now(), arrival, id});
      return;
    }
    const double jitter_ms = o_.jitter_ms * (2.0 * unit_(rng_) - 1.0);
    const double hold_ms = std::max(0.0, o_.delay_ms + jitter_ms);
    if (hold_ms <= 0.0) {
      release(q, {Clock::now(), arrival, id});
      return;
    }
    ++counts_.delayed;
    held_.push({Clock::now() + std::chrono::microseconds(static_cast<std::int64_t>(hold_ms * 1e3)), arrival, id});
  }

  /// Releases what is due (everything when `all`); the time until the next release, ms
  /// (-1: nothing held).
  int release_due(nfq_q_handle* q, bool all = false) {
    const auto now = Clock::now();
    while (!held_.empty() && (all || held_.top().release_at <= now)) {
      const Held h = held_.top();
      held_.pop();
      release(q, h);
    }
    if (held_.empty()) return -1;
    const auto wait = std::chrono::ceil<std::chrono::milliseconds>(held_.top().release_at - now).count();
    return static_cast<int>(std::max<std::int64_t>(0, wait));
  }

  const Counts& counts() const { return counts_; }

 private:
  void release(nfq_q_handle* q, const Held& h) {
    // A packet that leaves after one that arrived later was overtaken: reordered.
    if (released_any_ && h.arrival < newest_released_) ++counts_.overtaken;
    newest_released_ = std::max(newest_released_, h.arrival);
    released_any_ = true;
    verdict(q, h.packet_id, NF_ACCEPT);
  }
  static void verdict(nfq_q_handle* q, std::uint32_t id, std::uint32_t v) {
    if (nfq_set_verdict(q, id, v, 0, nullptr) < 0) std::perror("netfault: nfq_set_verdict");
  }

  Options o_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> unit_{0.0, 1.0};
  std::priority_queue<Held, std::vector<Held>, std::greater<>> held_;
  std::uint64_t next_arrival_ = 0, newest_released_ = 0;
  bool released_any_ = false;
  Counts counts_;
};

int on_queued(nfq_q_handle* q, nfgenmsg*, nfq_data* nfa, void* data) {
  const nfqnl_msg_packet_hdr* ph = nfq_get_msg_packet_hdr(nfa);
  if (ph != nullptr) static_cast<Faults*>(data)->on_packet(q, ntohl(ph->packet_id));
  return 0;
}

double probability(const std::string& flag, const char* text) {
  const double p = std::stod(text);
  if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument(flag + ": expected a probability in [0, 1], got " + text);
  return p;
}
double milliseconds(const std::string& flag, const char* text) {
  const double ms = std::stod(text);
  if (!(ms >= 0.0 && ms <= 10000.0)) throw std::invalid_argument(flag + ": expected 0..10000 ms, got " + text);
  return ms;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--clean-until-hup") {
      o.clean_until_hup = true;
      continue;
    }
    if (i + 1 >= argc) throw std::invalid_argument(flag + ": missing value");
    const char* v = argv[++i];
    if (flag == "--queue") o.queue = static_cast<std::uint16_t>(std::stoul(v));
    else if (flag == "--loss") o.loss = probability(flag, v);
    else if (flag == "--delay-ms") o.delay_ms = milliseconds(flag, v);
    else if (flag == "--jitter-ms") o.jitter_ms = milliseconds(flag, v);
    else if (flag == "--reorder") o.reorder = probability(flag, v);
    else if (flag == "--seed") o.seed = std::stoull(v);
    else throw std::invalid_argument("unknown option '" + flag + "' (--queue --loss --delay-ms --jitter-ms --reorder --seed --clean-until-hup)");
  }
  return o;
}

void on_signal(int sig) {
  if (sig == SIGUSR1) g_partition = 1;
  else if (sig == SIGUSR2) g_partition = 0;
  else if (sig == SIGHUP) g_impaired = 1;
  else g_stop = 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  try {
    o = parse(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "netfault: %s\n", e.what());
    return 2;
  }
  struct sigaction sa {};
  sa.sa_handler = on_signal;  // no SA_RESTART: poll returns EINTR
  for (int s : {SIGUSR1, SIGUSR2, SIGHUP, SIGINT, SIGTERM}) sigaction(s, &sa, nullptr);
  if (o.clean_until_hup) g_impaired = 0;

  Faults faults(o);
  nfq_handle* h = nfq_open();
  if (h == nullptr) {
    std::perror("netfault: nfq_open");
    return 1;
  }
  nfq_q_handle* q = nfq_create_queue(h, o.queue, &on_queued, &faults);
  if (q == nullptr) {
    std::fprintf(stderr, "netfault: cannot bind NFQUEUE %u (another listener? no CAP_NET_ADMIN?)\n", o.queue);
    return 1;
  }
  nfq_set_mode(q, NFQNL_COPY_META, 0);  // verdicts only: the payload stays in the kernel
  nfq_set_queue_maxlen(q, 65536);
  const int fd = nfq_fd(h);
  std::printf("netfault: queue %u ready\n", o.queue);
  std::fflush(stdout);

  std::vector<char> buf(1 << 16);
  while (!g_stop) {
    pollfd p{fd, POLLIN, 0};
    const int r = ::poll(&p, 1, faults.release_due(q));
    if (r < 0 && errno != EINTR) {
      std::perror("netfault: poll");
      break;
    }
    if (r > 0 && (p.revents & POLLIN)) {
      const ssize_t n = ::recv(fd, buf.data(), buf.size(), MSG_DONTWAIT);
      if (n > 0) nfq_handle_packet(h, buf.data(), static_cast<int>(n));
      else if (n < 0 && errno == ENOBUFS) std::fprintf(stderr, "netfault: queue overrun (packets dropped by the kernel)\n");
    }
  }
  faults.release_due(q, true);
  nfq_destroy_queue(q);
  nfq_close(h);
  const Counts& c = faults.counts();
  std::printf("{\"packets\": %llu, \"lost\": %llu, \"partitioned\": %llu, \"delayed\": %llu, \"overtaking\": %llu, "
              "\"overtaken\": %llu}\n",
              static_cast<unsigned long long>(c.packets), static_cast<unsigned long long>(c.lost),
              static_cast<unsigned long long>(c.partitioned), static_cast<unsigned long long>(c.delayed),
              static_cast<unsigned long long>(c.overtaking), static_cast<unsigned long long>(c.overtaken));
  return 0;
}
