#pragma once
// Whether the calling thread is Cyclone's multicast receive thread ("recvMC"), e.g. inside
// a data-available listener. A listener that writes on a reliable writer may block until
// readers acknowledge; acknowledgements arrive unicast, on the participant's "recvUC"
// thread (or on the single "recv" thread when Internal/MultipleReceiveThreads is off).
// Blocking that very thread would wait for the acknowledgements it has to process itself
// (until max_blocking). Writing from the multicast receive thread cannot block it.
#include <pthread.h>

#include <cstring>

namespace tf::dds {

inline bool on_multicast_receive_thread() {
  char name[16] = {};
  if (pthread_getname_np(pthread_self(), name, sizeof name) != 0) return false;
  return std::strcmp(name, "recvMC") == 0;
}

}  // namespace tf::dds
