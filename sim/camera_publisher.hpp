#pragma once
// The sim's synthetic cameras in the lockstep: at each step, for every UAV whose camera is
// due (every period_steps steps) and that can see at least one marker, render the frame
// (sim/camera CameraRenderer) and publish it on r<i>/camera/image stamped with the step,
// before the truth of that step, and its half-size preview on r<i>/camera/preview while a
// view (the recording dashboard) reads that topic. The truth flags which robots got a frame, and
// their agents answer the step only after processing it (DESIGN.md, Lockstep time).
#include <memory>
#include <string>
#include <vector>

#include "common/core/byte_codec.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/topic.hpp"
#include "common/scenario/scenario.hpp"
#include "sim/camera/camera_renderer.hpp"
#include "sim/world/world.hpp"

namespace tcf::sim {

class CameraPublisher {
 public:
  /// Cameras for every robot whose type has one; `pois` are the markers drawn.
  /// `noise_seed` seeds each UAV's image noise (seed + robot id) when render adds noise.
  /// The scenario's sensing model sets the exposure (motion blur, gain) and the noise unless
  /// `render` sets one; the lens is each camera's (CameraConfig::distortion).
  CameraPublisher(const dds::Participant& participant, const Scenario& scenario,
                  const std::vector<Poi>& pois, const RenderParams& render,
                  std::uint64_t noise_seed);
  ~CameraPublisher();

  /// Robots (scenario order) that have a camera.
  int cameras() const;

  /// Renders and publishes the frames due at world.step(); returns, per body, whether a
  /// frame was published.
  std::vector<bool> publish_due(const World& world);

  long frames_published() const { return frames_; }
  /// Of those, the frames whose preview was published (a preview reader was matched).
  long previews_published() const { return previews_; }

  /// Checkpoint (sim --resume): each camera's image-noise generator and the frame count,
  /// so that a resumed sim draws the same frames. They change only with a frame: changed()
  /// says whether one was drawn since the last save().
  bool changed() const { return saved_frames_ != frames_; }
  void save(ByteWriter& out);
  /// Restores what save() wrote for the same scenario; throws std::runtime_error when the
  /// checkpoint does not fit.
  void restore(ByteReader& in);

 private:
  struct Camera;
  std::vector<std::unique_ptr<Camera>> cameras_;  // per body, null without a camera
  long frames_ = 0;
  long previews_ = 0;       // not checkpointed: a count for the log, not the lockstep's state
  long saved_frames_ = -1;  // frames_ at the last save()
};

}  // namespace tcf::sim
