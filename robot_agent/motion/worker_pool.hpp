#pragma once
// A fixed set of worker threads that run one parallel loop at a time (the caller's thread
// takes part). Work is handed out in chunks from an atomic counter, so uneven agents
// (crowded ones cost more) balance out. With one thread everything runs inline.
#include <atomic>
#include <functional>
#include <thread>
#include <vector>

namespace tcf::motion {

class WorkerPool {
 public:
  /// threads >= 1 (1: no extra thread).
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  /// Calls body(begin, end, thread_index) over [0, count) in chunks of `chunk`; returns when
  /// all are done. thread_index is in [0, threads()).
  void parallel_for(int count, int chunk, const std::function<void(int, int, int)>& body);

 private:
  void run_chunks(int thread_index);
  void worker_main(int thread_index);

  std::vector<std::thread> workers_;
  std::atomic<unsigned> generation_{0};
  std::atomic<int> next_{0};
  std::atomic<int> busy_{0};
  std::atomic<bool> stop_{false};
  int count_ = 0;
  int chunk_ = 1;
  const std::function<void(int, int, int)>* body_ = nullptr;
};

}  // namespace tcf::motion
