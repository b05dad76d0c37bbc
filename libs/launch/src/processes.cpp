#include "tf/launch/processes.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <thread>

#include <spdlog/spdlog.h>

extern char** environ;

namespace tf::launch {
namespace {

// Self-pipe: the signal handler only writes the signal number; poll() wakes on it.
int g_signal_pipe[2] = {-1, -1};

void on_stop_signal(int signo) {
  const unsigned char byte = static_cast<unsigned char>(signo);
  const int saved = errno;
  [[maybe_unused]] const ssize_t n = ::write(g_signal_pipe[1], &byte, 1);
  errno = saved;
}

void install_signal_pipe() {
  if (g_signal_pipe[0] >= 0) return;
  if (::pipe2(g_signal_pipe, O_CLOEXEC | O_NONBLOCK) != 0) throw std::runtime_error("cannot create the signal pipe");
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  // A closed terminal or log pipe must not kill the launcher before it stops its children.
  ::signal(SIGPIPE, SIG_IGN);
}

// What the child reports on its CLOEXEC status pipe before exec (EOF: exec succeeded).
enum class Stage : int { kAffinity = 1, kPriority = 2, kExec = 3, kSetup = 4 };
struct StatusRecord {
  Stage stage;
  int error;
};

void report(int fd, Stage stage, int error) {
  const StatusRecord r{stage, error};
  [[maybe_unused]] const ssize_t n = ::write(fd, &r, sizeof r);
}

std::vector<std::string> environment_with(const std::vector<deploy::EnvVar>& overrides) {
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry(*e);
    const std::string name = entry.substr(0, entry.find('='));
    bool replaced = false;
    for (const auto& o : overrides) replaced = replaced || o.name == name;
    if (!replaced) env.push_back(entry);
  }
  for (const auto& o : overrides) env.push_back(o.name + "=" + o.value);
  return env;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> p;
  for (auto& s : strings) p.push_back(s.data());
  p.push_back(nullptr);
  return p;
}

}  // namespace

std::string ExitStatus::describe() const {
  if (signal == 0) return "exited with code " + std::to_string(code);
  const char* abbrev = sigabbrev_np(signal);
  return "was killed by signal " + std::to_string(signal) + (abbrev ? std::string(" (SIG") + abbrev + ")" : "");
}

Processes::Processes(std::optional<std::filesystem::path> log_dir) : log_dir_(std::move(log_dir)) {
  install_signal_pipe();
  if (log_dir_) std::filesystem::create_directories(*log_dir_);
}

Processes::~Processes() {
  for (auto& c : children_) {
    if (c.pid > 0) {
      ::kill(-c.pid, SIGKILL);
      int status = 0;
      ::waitpid(c.pid, &status, 0);
      c.pid = -1;
    }
    if (c.output_fd >= 0) ::close(c.output_fd);
  }
}

std::size_t Processes::add(ChildSpec spec) {
  Child child;
  child.spec = std::move(spec);
  children_.push_back(std::move(child));
  return children_.size() - 1;
}

pid_t Processes::start(std::size_t id) {
  Child& c = children_.at(id);
  if (c.pid > 0) throw std::logic_error("service '" + c.spec.name + "' is already running");
  if (c.output_fd >= 0) {
    drain(c, true);
    ::close(c.output_fd);
    c.output_fd = -1;
  }
  if (log_dir_ && !c.log.is_open()) {
    c.log.open(*log_dir_ / (c.spec.name + ".log"), std::ios::trunc);
    if (!c.log) throw std::runtime_error("cannot write " + (*log_dir_ / (c.spec.name + ".log")).string());
  }
  if (c.starts > 0 && c.log.is_open()) c.log << "--- trustfly up: restart " << c.starts << " ---\n";

  // Everything the child needs is prepared here: between fork and exec a multithreaded
  // parent's child may only make async-signal-safe calls.
  std::vector<std::string> argv_strings{c.spec.executable.string()};
  argv_strings.insert(argv_strings.end(), c.spec.args.begin(), c.spec.args.end());
  std::vector<std::string> env_strings = environment_with(c.spec.env);
  std::vector<char*> argv = pointers(argv_strings);
  std::vector<char*> envp = pointers(env_strings);
  cpu_set_t cpus;
  CPU_ZERO(&cpus);
  for (int cpu : c.spec.cpus) CPU_SET(static_cast<std::size_t>(cpu), &cpus);
  const bool pin = !c.spec.cpus.empty();
  const std::optional<deploy::Priority> priority = c.spec.priority;

  int output[2], status[2];
  if (::pipe2(output, O_CLOEXEC) != 0) throw std::runtime_error("cannot create an output pipe: " + std::string(std::strerror(errno)));
  if (::pipe2(status, O_CLOEXEC) != 0) {
    ::close(output[0]);
    ::close(output[1]);
    throw std::runtime_error("cannot create a status pipe: " + std::string(std::strerror(errno)));
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int e = errno;
    for (int fd : {output[0], output[1], status[0], status[1]}) ::close(fd);
    throw std::runtime_error("cannot start service '" + c.spec.name + "': fork: " + std::strerror(e));
  }
  if (pid == 0) {
    // Child: own process group, dies with the launcher, stdout+stderr into one pipe (so
    // lines keep their order), default signal dispositions, then pin, prioritise, exec.
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);  // the launcher died before prctl
    if (::dup2(output[1], STDOUT_FILENO) < 0 || ::dup2(output[1], STDERR_FILENO) < 0) {
      report(status[1], Stage::kSetup, errno);
      ::_exit(127);
    }
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) ::dup2(devnull, STDIN_FILENO);
    ::signal(SIGPIPE, SIG_DFL);
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    if (pin && ::sched_setaffinity(0, sizeof cpus, &cpus) != 0) report(status[1], Stage::kAffinity, errno);
    if (priority) {
      int rc = 0;
      if (priority->kind == deploy::Priority::Kind::kFifo) {
        sched_param param{};
        param.sched_priority = priority->value;
        rc = ::sched_setscheduler(0, SCHED_FIFO, &param);
      } else {
        rc = ::setpriority(PRIO_PROCESS, 0, priority->value);
      }
      if (rc != 0) report(status[1], Stage::kPriority, errno);
    }
    ::execve(argv[0], argv.data(), envp.data());
    report(status[1], Stage::kExec, errno);
    ::_exit(127);
  }
  // Parent. Set the group from this side too, so that kill(-pid) works even if the
  // child has not run yet.
  ::setpgid(pid, pid);
  ::close(output[1]);
  ::close(status[1]);
  bool exec_failed = false;
  std::string exec_error;
  StatusRecord r{};
  while (true) {
    const ssize_t n = ::read(status[0], &r, sizeof r);
    if (n < 0 && errno == EINTR) continue;
    if (n != static_cast<ssize_t>(sizeof r)) break;  // EOF: exec succeeded (or the child died)
    const std::string why = std::strerror(r.error);
    switch (r.stage) {
      case Stage::kAffinity:
        spdlog::warn("{}: cannot pin to CPU(s) as the manifest asks ({}); it runs unpinned", c.spec.name, why);
        break;
      case Stage::kPriority:
        spdlog::warn("{}: cannot set {} {} ({}); it runs with the default scheduling", c.spec.name,
                     priority->kind == deploy::Priority::Kind::kFifo ? "SCHED_FIFO priority" : "nice",
                     priority->value, r.error == EPERM ? why + ": needs CAP_SYS_NICE or an rtprio limit" : why);
        break;
      case Stage::kExec:
      case Stage::kSetup:
        exec_failed = true;
        exec_error = (r.stage == Stage::kExec ? "cannot execute " + c.spec.executable.string() + ": "
                                              : std::string("cannot set up the process: ")) + why;
        break;
    }
  }
  ::close(status[0]);
  if (exec_failed) {
    int ignored = 0;
    ::waitpid(pid, &ignored, 0);
    ::close(output[0]);
    throw std::runtime_error("cannot start service '" + c.spec.name + "': " + exec_error);
  }
  ::fcntl(output[0], F_SETFL, ::fcntl(output[0], F_GETFL) | O_NONBLOCK);
  c.pid = pid;
  c.output_fd = output[0];
  ++c.starts;
  c.started_at = std::chrono::steady_clock::now();
  c.next_rss_sample = c.started_at + kRssSettle;
  c.next_high_water_look = c.started_at;
  c.rss = {};
  started_pids_.push_back(pid);
  return pid;
}

void Processes::emit(Child& c, const std::string& line) {
  std::string out = "[" + c.spec.name + "] " + line + "\n";
  std::fwrite(out.data(), 1, out.size(), stderr);
  if (c.log.is_open()) c.log << line << '\n';
}

void Processes::drain(Child& c, bool to_eof) {
  if (c.output_fd < 0) return;
  char buffer[4096];
  while (true) {
    const ssize_t n = ::read(c.output_fd, buffer, sizeof buffer);
    if (n > 0) {
      c.partial_line.append(buffer, static_cast<std::size_t>(n));
      std::size_t start = 0, end;
      while ((end = c.partial_line.find('\n', start)) != std::string::npos) {
        emit(c, c.partial_line.substr(start, end - start));
        start = end + 1;
      }
      c.partial_line.erase(0, start);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno == EAGAIN && !to_eof) break;
    if (n < 0 && errno == EAGAIN) {
      // The process ended but a descendant may still hold the pipe: do not wait for it.
      break;
    }
    // EOF (or an error): flush the last, unterminated line.
    if (!c.partial_line.empty()) emit(c, c.partial_line);
    c.partial_line.clear();
    ::close(c.output_fd);
    c.output_fd = -1;
    break;
  }
  std::fflush(stderr);
  if (c.log.is_open()) c.log.flush();
}

namespace {
// VmHWM and VmRSS of /proc/<pid>/status, MiB (kB there). VmHWM counts from exec: the
// wait4 rusage peak would include the launcher's own image the child had before exec.
bool read_memory_mb(pid_t pid, double& high_water_mb, double& resident_mb) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  bool found_hwm = false, found_rss = false;
  while (status >> key) {
    long kb = 0;
    if (key == "VmHWM:" && status >> kb) {
      high_water_mb = static_cast<double>(kb) / 1024.0;
      found_hwm = true;
    } else if (key == "VmRSS:" && status >> kb) {
      resident_mb = static_cast<double>(kb) / 1024.0;
      found_rss = true;
    }
    status.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  }
  return found_hwm && found_rss;
}
}  // namespace

void Processes::sample_rss(Child& c) {
  const auto now = std::chrono::steady_clock::now();
  if (now < c.next_high_water_look) return;
  c.next_high_water_look = now + std::chrono::milliseconds(50);
  double high_water_mb = 0.0, resident_mb = 0.0;
  if (!read_memory_mb(c.pid, high_water_mb, resident_mb)) return;  // a zombie has no memory map
  c.rss.high_water_mb = std::max(c.rss.high_water_mb, high_water_mb);
  if (now < c.next_rss_sample) return;
  c.next_rss_sample = now + std::chrono::seconds(1);
  if (!c.rss.sampled) c.rss.settled_mb = resident_mb;
  if (c.rss.minute_mb == 0.0 && now - c.started_at >= std::chrono::seconds(60)) c.rss.minute_mb = resident_mb;
  c.rss.newest_mb = resident_mb;
  c.rss.sampled = true;
}

std::vector<Processes::Exit> Processes::reap() {
  std::vector<Exit> exits;
  for (std::size_t id = 0; id < children_.size(); ++id) {
    Child& c = children_[id];
    if (c.pid <= 0) continue;
    int status = 0;
    const pid_t r = ::waitpid(c.pid, &status, WNOHANG);
    if (r != c.pid) {
      sample_rss(c);
      continue;
    }
    ExitStatus s;
    // Missed at most the last 50 ms of growth (a look per poll while it ran).
    s.peak_rss_mb = c.rss.high_water_mb;
    if (WIFEXITED(status)) s.code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) s.signal = WTERMSIG(status);
    // The leader is gone; anything left in its group goes with it.
    ::kill(-c.pid, SIGKILL);
    drain(c, true);
    if (!c.partial_line.empty()) {
      emit(c, c.partial_line);
      c.partial_line.clear();
    }
    exits.push_back({id, c.pid, s, c.rss});
    c.pid = -1;
  }
  return exits;
}

std::vector<Processes::Exit> Processes::poll(std::chrono::milliseconds timeout) {
  std::vector<pollfd> fds{{g_signal_pipe[0], POLLIN, 0}};
  std::vector<std::size_t> owner{children_.size()};
  for (std::size_t id = 0; id < children_.size(); ++id) {
    if (children_[id].output_fd >= 0) {
      fds.push_back({children_[id].output_fd, POLLIN, 0});
      owner.push_back(id);
    }
  }
  // Exits are found by waitpid, not by poll: wake at least every 20 ms to reap.
  const int wait_ms = static_cast<int>(std::min<std::chrono::milliseconds::rep>(timeout.count(), 20));
  const int n = ::poll(fds.data(), fds.size(), wait_ms);
  if (n > 0) {
    if (fds[0].revents & POLLIN) {
      unsigned char byte = 0;
      while (::read(g_signal_pipe[0], &byte, 1) == 1) {
        if (stop_signal_ == 0) stop_signal_ = byte;
      }
    }
    for (std::size_t i = 1; i < fds.size(); ++i) {
      if (fds[i].revents & (POLLIN | POLLHUP | POLLERR)) drain(children_[owner[i]], false);
    }
  }
  return reap();
}

void Processes::kill(std::size_t id) {
  if (children_.at(id).pid > 0) ::kill(-children_[id].pid, SIGKILL);
}

std::vector<Processes::Exit> Processes::stop_all(const std::vector<std::size_t>& order,
                                                   std::chrono::nanoseconds grace) {
  std::vector<Exit> exits;
  for (std::size_t id : order) {
    if (children_.at(id).pid > 0) ::kill(-children_[id].pid, SIGTERM);
  }
  const auto give_up = std::chrono::steady_clock::now() + grace;
  auto any_running = [&] {
    for (const auto& c : children_)
      if (c.pid > 0) return true;
    return false;
  };
  while (any_running() && std::chrono::steady_clock::now() < give_up) {
    for (auto& e : poll(std::chrono::milliseconds(20))) exits.push_back(e);
  }
  for (auto& c : children_) {
    if (c.pid <= 0) continue;
    spdlog::warn("{} (pid {}) did not stop within {:.1f} s of SIGTERM: SIGKILL", c.spec.name, c.pid,
                 std::chrono::duration<double>(grace).count());
    ::kill(-c.pid, SIGKILL);
  }
  while (any_running()) {
    for (auto& e : poll(std::chrono::milliseconds(20))) exits.push_back(e);
  }
  return exits;
}

}  // namespace tf::launch
