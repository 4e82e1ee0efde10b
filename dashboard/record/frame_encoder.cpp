#include "dashboard/record/frame_encoder.hpp"

#include "dashboard/record/camera_image.hpp"

namespace tcf::dash {

FrameEncoder::FrameEncoder(int jpeg_quality, std::size_t queue_frames)
    : quality_(jpeg_quality), capacity_(queue_frames), worker_([this] { run(); }) {}

FrameEncoder::~FrameEncoder() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  worker_.join();
}

void FrameEncoder::submit(Frame frame) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < capacity_; });
  busy_.insert(frame.step);
  queue_.push_back(std::move(frame));
  changed_.notify_all();
}

std::vector<FrameEncoder::Encoded> FrameEncoder::take(long long before_step) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return busy_.empty() || *busy_.begin() >= before_step; });
  std::vector<Encoded> out;
  const auto end = done_.lower_bound(before_step);
  for (auto it = done_.begin(); it != end; ++it) out.push_back(std::move(it->second));
  done_.erase(done_.begin(), end);
  return out;
}

void FrameEncoder::run() {
  while (true) {
    Frame frame{};
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return stop_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping, and nothing left to encode
      frame = std::move(queue_.front());
      queue_.pop_front();
    }
    changed_.notify_all();  // room in the queue
    const std::string id = "r" + std::to_string(frame.robot_id);
    Encoded encoded{frame.step, frame.robot_id,
                    compressed_image_cdr(
                        frame.stamp_ns, id, "jpeg",
                        encode_jpeg_gray(frame.pixels.get(), frame.width, frame.height, quality_))};
    {
      std::lock_guard lock(mutex_);
      done_.emplace(frame.step, std::move(encoded));
      busy_.erase(busy_.find(frame.step));
    }
    changed_.notify_all();
  }
}

}  // namespace tcf::dash
