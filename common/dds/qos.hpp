#pragma once
// QoS presets named after their use (DESIGN.md, Topics). Each topic's writer and readers
// use the same preset, so requested and offered QoS always match.
#include <dds/dds.h>

#include <memory>

namespace tcf::dds {

/// Owning dds_qos_t.
class Qos {
 public:
  Qos();
  Qos(const Qos& other);
  Qos& operator=(const Qos&) = delete;
  Qos(Qos&&) noexcept = default;
  const dds_qos_t* get() const { return qos_.get(); }
  dds_qos_t* get() { return qos_.get(); }

 private:
  struct Deleter {
    void operator()(dds_qos_t* qos) const { dds_delete_qos(qos); }
  };
  std::unique_ptr<dds_qos_t, Deleter> qos_;
};

/// History depth every reader keeps per instance (see reader_qos).
inline constexpr int kReaderDepth = 8;

/// The QoS a reader uses for a preset: the same, with keep-last history of at least
/// kReaderDepth, so that a second writer of the same instance (a stray or malformed
/// publisher) cannot overwrite a sample before the reader takes it. Writers keep the
/// preset's depth (late joiners get only the newest sample per instance).
Qos reader_qos(const Qos& qos);

namespace qos {

/// Latest value per key for late joiners: reliable, transient-local, keep last 1.
/// Announces, task sequences, task status, POI estimates, mission status.
Qos latched();

/// Samples per instance a latched_keep_all() writer keeps: more than any mission writes
/// (16T-3R: about 600 detection frames per UAV).
inline constexpr int kLatchedHistoryDepth = 100000;

/// A stream of which no sample may be lost, also for late joiners: reliable,
/// transient-local, the whole history (keep last kLatchedHistoryDepth, so a writer never
/// blocks on a dead reader). poi/detections, POI estimates: topics with few instances.
/// Not for topics keyed by task or request: Cyclone's writer history gives each new
/// instance an index of `depth` slots, allocated and cleared on its first write (800 kB,
/// 1-5 ms on a loaded machine, per new key).
Qos latched_keep_all();

/// latched_keep_all() whose late joiners get the whole history too, not only the newest
/// sample of each instance (what Cyclone's durability service keeps by default): a
/// coordinator restarted mid-mission gets every frame's poi/detections (keyed by robot).
/// For writers of few instances only, as latched_keep_all().
Qos latched_history();

/// Statuses per task a mission/task_status writer keeps: more than the deepest reader of the
/// topic holds (the recording dashboard: 64 per task). A reader that matches late gets the
/// newest status of each task, as from latched_keep_all() (Cyclone's durability service
/// keeps 1 per key by default, whatever the history depth); a new task costs a 2 kB index
/// instead of 800 kB (docs/benchmarks/requests.md).
inline constexpr int kTaskStatusHistoryDepth = 256;

/// mission/task_status (keyed by task; the agents' statuses, the coordinator's cancels):
/// reliable, transient-local, keep last kTaskStatusHistoryDepth.
Qos task_status();

/// Periodic state: reliable, volatile, keep last 1, automatic liveliness with a lease of
/// `lease_s` seconds so readers notice a robot that went silent. fleet/state.
Qos state(double lease_s = 5.0);

/// Lockstep traffic (truth snapshots, velocity commands, camera frames): reliable, keep
/// last 1, transient-local so a reader that matches after the write still gets the
/// current step (the lockstep never has more than one step in flight).
Qos lockstep();

}  // namespace qos
}  // namespace tcf::dds
