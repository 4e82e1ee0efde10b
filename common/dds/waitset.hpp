#pragma once
// Blocks a process until one of its readers has data, a timeout passes, or a stop is
// requested (SIGINT / SIGTERM, see shutdown.hpp).
#include <dds/dds.h>

#include <chrono>
#include <vector>

#include "common/dds/entity.hpp"
#include "common/dds/participant.hpp"

namespace tcf::dds {

class WaitSet {
 public:
  explicit WaitSet(const Participant& participant);

  /// Wakes wait() when `condition` triggers (e.g. Reader::data_available()); `arg` names
  /// it in wait()'s list of triggered conditions (default: the condition's handle).
  void attach(dds_entity_t condition);
  void attach(dds_entity_t condition, dds_attach_t arg);
  void detach(dds_entity_t condition);

  /// Waits up to `timeout`; returns true when something triggered, false on timeout or
  /// stop request. Wakes at least every 100 ms to look at the stop flag. With `triggered`,
  /// fills it with the args of every condition that triggered (empty on false).
  bool wait(std::chrono::duration<double> timeout, std::vector<dds_attach_t>* triggered = nullptr);

 private:
  Entity waitset_;
  std::size_t attached_ = 0;
};

}  // namespace tcf::dds
