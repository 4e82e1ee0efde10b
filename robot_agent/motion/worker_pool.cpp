#include "robot_agent/motion/worker_pool.hpp"

#include <algorithm>

namespace tcf::motion {

WorkerPool::WorkerPool(int threads) {
  for (int t = 1; t < std::max(1, threads); ++t) {
    workers_.emplace_back([this, t] { worker_main(t); });
  }
}

WorkerPool::~WorkerPool() {
  stop_.store(true);
  generation_.fetch_add(1);
  generation_.notify_all();
  for (auto& w : workers_) w.join();
}

void WorkerPool::run_chunks(int thread_index) {
  for (;;) {
    const int begin = next_.fetch_add(chunk_);
    if (begin >= count_) break;
    (*body_)(begin, std::min(count_, begin + chunk_), thread_index);
  }
}

void WorkerPool::worker_main(int thread_index) {
  unsigned seen = 0;
  for (;;) {
    generation_.wait(seen);
    seen = generation_.load();
    if (stop_.load()) return;
    run_chunks(thread_index);
    if (busy_.fetch_sub(1) == 1) busy_.notify_all();
  }
}

void WorkerPool::parallel_for(int count, int chunk,
                              const std::function<void(int, int, int)>& body) {
  if (workers_.empty() || count <= chunk) {
    if (count > 0) body(0, count, 0);
    return;
  }
  count_ = count;
  chunk_ = std::max(1, chunk);
  body_ = &body;
  next_.store(0);
  busy_.store(static_cast<int>(workers_.size()));
  generation_.fetch_add(1);
  generation_.notify_all();
  run_chunks(0);
  for (int b = busy_.load(); b != 0; b = busy_.load()) busy_.wait(b);
}

}  // namespace tcf::motion
