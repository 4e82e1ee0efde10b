#pragma once
// The sim's checkpoint (<out>/sim_checkpoint.0 and .1, common/core/checkpoint_file.hpp):
// written at every step once its hold is decided, before its snapshot, it holds the world (poses, velocities, lost flags,
// travelled distances, separation and obstacle-clearance records), the lockstep's state
// (sim/lockstep_state.hpp) and how many bytes of trajectory.jsonl belong to the steps
// before. The cameras' image-noise generators (some 7 kB of text each) change only with a
// frame: they go to <out>/sim_cameras.0 and .1 only then, and the step's checkpoint names
// the sequence number of theirs (the other slot keeps the one before, so a checkpoint cut
// short falls back to a matching pair). `sim --resume` reads it back, truncates the
// log there and goes on with the same step (its hold not decided again): the log comes out byte-identical to an
// unkilled run's.
#include <cstdint>
#include <filesystem>
#include <optional>

#include "common/core/checkpoint_file.hpp"
#include "sim/camera_publisher.hpp"
#include "sim/lockstep_state.hpp"
#include "sim/world/trajectory_log.hpp"
#include "sim/world/world.hpp"

namespace tcf::sim {

class SimCheckpoint {
 public:
  /// The slot files in `out_dir`; throws InputError naming them when they cannot be opened.
  explicit SimCheckpoint(const std::filesystem::path& out_dir);

  /// Flushes `log` and writes the checkpoint of this moment.
  void save(const World& world, const LockstepState& state, CameraPublisher* cameras,
            TrajectoryLog& log);

  struct Loaded {
    LockstepState state;
    std::uint64_t trajectory_bytes = 0;
  };
  /// Restores `world` and `cameras` from the newest complete checkpoint; nullopt when there
  /// is none (empty slot files). Throws InputError naming the file when neither slot is
  /// complete or it does not fit this scenario, step length or camera set.
  std::optional<Loaded> load(World& world, CameraPublisher* cameras);

  /// Forgets any checkpoint (a fresh run).
  void clear() {
    file_.remove();
    camera_file_.remove();
  }

 private:
  std::filesystem::path base_;
  CheckpointFile file_;
  CheckpointFile camera_file_;
  ByteWriter buffer_;         // reused: no allocation per step once warmed up
  ByteWriter camera_buffer_;  // likewise
};

}  // namespace tcf::sim
