#pragma once
// ArrivalGate: wakes a WaitSet once a number of samples has arrived on a set of readers,
// instead of once per sample. In the lockstep a process waits for many samples of one step
// (the sim for every robot's command, an agent process for each of its robots' truth);
// a WaitSet on each reader's condition woke its thread about once per sample, and at 100
// robots those wake-ups (context switches) cost more than the samples. A data-available
// listener on each reader, run in Cyclone's receive thread, notes the reader's index; the
// gate's guard condition triggers when as many have arrived as the waiter asked for.
//
//   gate.watch(reader, i[, w])  for each reader, once; a sample of it counts w arrivals
//   waitset.attach(gate.condition(), arg)
//   gate.drain(&arrived)        the indices noted since the last drain (resets the gate)
//   gate.arm(n)                 trigger once n indices are noted (at once when already)
//
// A reader with the listener keeps its read condition; only the gate reports its arrivals.
#include <dds/dds.h>

#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

#include "common/dds/entity.hpp"
#include "common/dds/participant.hpp"

namespace tcf::dds {

class ArrivalGate {
 public:
  explicit ArrivalGate(const Participant& participant);
  /// Removes its listeners from every watched reader (so none calls into a dead gate).
  ~ArrivalGate();
  ArrivalGate(const ArrivalGate&) = delete;
  ArrivalGate& operator=(const ArrivalGate&) = delete;

  /// Notes `index` whenever a sample arrives on `reader` (it must outlive the gate or be
  /// unwatched first), counting `weight` arrivals towards arm()'s count: an agent host's
  /// batch stands for all its robots' truths.
  void watch(dds_entity_t reader, int index, std::size_t weight = 1);
  /// Stops noting arrivals on `reader` (e.g. its robot's agent ended).
  void unwatch(dds_entity_t reader);

  /// The guard condition to attach to a WaitSet.
  dds_entity_t condition() const { return guard_.get(); }
  /// Triggers the condition once arrivals weighing `count` are noted since the last drain.
  void arm(std::size_t count);
  /// Moves the indices noted since the last drain into `arrived` (in arrival order, an
  /// index once per sample) and resets the condition and the target.
  void drain(std::vector<int>* arrived);

 private:
  struct Slot {
    ArrivalGate* gate;
    int index;
    dds_entity_t reader;
    std::size_t weight;
  };
  static void on_data_available(dds_entity_t reader, void* arg);
  void note(int index, std::size_t weight);
  void trigger_locked();

  Entity guard_;
  std::vector<std::unique_ptr<Slot>> slots_;  // stable addresses: the listeners' args
  std::mutex mutex_;
  std::vector<int> noted_;  // guarded by mutex_
  std::size_t count_ = 0;   // guarded by mutex_: the weight of noted_
  std::size_t target_;      // guarded by mutex_; SIZE_MAX when not armed
};

}  // namespace tcf::dds
