#pragma once
// UAV camera frames to JPEG CompressedImage CDR on a worker thread, so the dashboard's DDS
// reader is not held up by the encoder (about 6 M instructions a 640 x 480 frame). The queue
// is bounded: when the worker falls behind, submit() waits rather than drops (a recording
// keeps the same frames in every run), and the DDS reader's history absorbs the pause.
// Results are collected by step: take(before) waits for every frame of an earlier step.
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace tcf::dash {

class FrameEncoder {
 public:
  struct Frame {
    long long step;
    std::uint64_t stamp_ns;
    int robot_id, width, height;
    /// mono8, row-major, width x height bytes; shared, not copied (a received frame's own
    /// memory, released once encoded).
    std::shared_ptr<const std::uint8_t> pixels;
  };
  struct Encoded {
    long long step;
    int robot_id;
    std::string cdr;  ///< sensor_msgs/msg/CompressedImage, frame id r<id>, format jpeg
  };

  FrameEncoder(int jpeg_quality, std::size_t queue_frames = 8);
  ~FrameEncoder();
  FrameEncoder(const FrameEncoder&) = delete;
  FrameEncoder& operator=(const FrameEncoder&) = delete;

  /// Queues a frame (waits while `queue_frames` are queued).
  void submit(Frame frame);
  /// Every encoded frame of a step < `before_step`, after waiting for those still queued.
  std::vector<Encoded> take(long long before_step);

 private:
  void run();

  int quality_;
  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Frame> queue_;
  std::multiset<long long> busy_;  // steps of frames queued or being encoded
  std::multimap<long long, Encoded> done_;
  bool stop_ = false;
  std::thread worker_;
};

}  // namespace tcf::dash
