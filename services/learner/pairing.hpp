#pragma once
// Pairs each measured state k with the wrench applied over [k-1, k], i.e. the command of
// step k-1 (Algorithm 2 labels step k-1 from x[k-1], x[k] and that wrench, (5.5)). The two
// arrive on different topics in no guaranteed order, so states wait here until their
// command is in, or is known to be lost (a newer command arrived, or the caller gives up
// waiting).
#include <cstdint>
#include <deque>
#include <optional>

#include "tf/esn/quadrotor_io.hpp"

namespace tf::learner {

class StatePairing {
 public:
  struct Pair {
    esn::StateSample state;
    double sim_time_s = 0.0;
    /// The command of step - 1; the newest older one if that was lost; zero before any.
    esn::AppliedWrench applied;
    bool exact = false;  ///< `applied` is the command of step - 1 itself
  };

  void add_state(const esn::StateSample& state, double sim_time_s) { states_.push_back({state, sim_time_s}); }
  void add_command(std::uint64_t step, const esn::AppliedWrench& applied) {
    commands_.push_back({step, applied});
    // Only the newest few matter: states are consumed in order, shortly after arrival.
    while (commands_.size() > kKeptCommands) commands_.pop_front();
  }
  bool has_state() const { return !states_.empty(); }
  std::uint64_t front_step() const { return states_.front().state.step; }

  /// The oldest state with its command, if that command is in, or lost, or `give_up`.
  std::optional<Pair> next(bool give_up) {
    if (states_.empty()) return std::nullopt;
    const auto& s = states_.front();
    Pair pair{s.state, s.sim_time_s, {}, false};
    const std::uint64_t k = s.state.step;
    bool newer_seen = false;
    const Command* older = nullptr;
    for (const auto& c : commands_) {
      if (k > 0 && c.step == k - 1) {
        pair.applied = c.applied;
        pair.exact = true;
      } else if (c.step >= k) {
        newer_seen = true;
      } else if (older == nullptr || c.step > older->step) {
        older = &c;
      }
    }
    if (!pair.exact) {
      // Step 0 has no previous interval (its label cannot be made anyway).
      if (k > 0 && !newer_seen && !give_up) return std::nullopt;
      if (older != nullptr) pair.applied = older->applied;
    }
    states_.pop_front();
    return pair;
  }

 private:
  static constexpr std::size_t kKeptCommands = 64;
  struct PendingState {
    esn::StateSample state;
    double sim_time_s;
  };
  struct Command {
    std::uint64_t step;
    esn::AppliedWrench applied;
  };
  std::deque<PendingState> states_;
  std::deque<Command> commands_;
};

}  // namespace tf::learner
