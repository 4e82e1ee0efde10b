#pragma once
// Blocks a process until one of its readers has data, a timeout passes, or a stop is
// requested (SIGINT / SIGTERM, see shutdown.hpp).
#include <dds/dds.h>

#include <chrono>

#include "common/dds/entity.hpp"
#include "common/dds/participant.hpp"

namespace tcf::dds {

class WaitSet {
 public:
  explicit WaitSet(const Participant& participant);

  /// Wakes wait() when `condition` triggers (e.g. Reader::data_available()).
  void attach(dds_entity_t condition);

  /// Waits up to `timeout`; returns true when something triggered, false on timeout or
  /// stop request. Wakes at least every 100 ms to look at the stop flag.
  bool wait(std::chrono::duration<double> timeout);

 private:
  Entity waitset_;
};

}  // namespace tcf::dds
