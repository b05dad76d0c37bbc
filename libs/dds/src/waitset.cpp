#include "tf/dds/waitset.hpp"

#include "tf/dds/error.hpp"

namespace tf::dds {

Waitset::Waitset(const Participant& participant)
    : participant_(participant.handle()), waitset_(check(dds_create_waitset(participant_), "creating a waitset")) {}

Waitset::~Waitset() {
  // Conditions are detached before they (and then the waitset) are deleted.
  for (const auto& c : conditions_) dds_waitset_detach(waitset_.handle(), c.handle());
  if (guard_) dds_waitset_detach(waitset_.handle(), guard_.handle());
}

void Waitset::attach(const EndpointBase& reader) {
  const std::string topic(reader.spec().name);
  Entity condition(check(dds_create_readcondition(reader.handle(), DDS_ANY_STATE),
                         "creating a read condition on '" + topic + "'"));
  check(dds_waitset_attach(waitset_.handle(), condition.handle(), 0), "attaching the read condition of '" + topic + "'");
  conditions_.push_back(std::move(condition));
}

void Waitset::attach_guard() {
  if (guard_) return;
  guard_ = Entity(check(dds_create_guardcondition(participant_), "creating a guard condition"));
  check(dds_waitset_attach(waitset_.handle(), guard_.handle(), 0), "attaching the guard condition");
}

void Waitset::wake() {
  if (guard_) dds_set_guardcondition(guard_.handle(), true);
}

bool Waitset::wait(std::chrono::nanoseconds timeout) {
  const dds_return_t n = check(dds_waitset_wait(waitset_.handle(), nullptr, 0, timeout.count()), "waiting");
  if (n > 0 && guard_) {
    bool triggered = false;
    dds_take_guardcondition(guard_.handle(), &triggered);
  }
  return n > 0;
}

}  // namespace tf::dds
