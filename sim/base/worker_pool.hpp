// WorkerPool: a few threads kept for the whole run, so a stage that splits its robots over both
// cores (the ray scan, the k-nearest graph, the law evaluation) costs one wake-up per step
// instead of starting threads. for_blocks(n, min_block, work) cuts [0, n) into contiguous blocks
// (at most one per thread, none smaller than min_block) and calls work(block, begin, end) for
// each, the first on the calling thread; it returns when all are done. A block's index and
// bounds depend only on n, min_block and the pool's size, and every work item writes only its
// own robots' outputs, so the results never depend on the thread count: reductions over robots
// are done by the caller afterwards, in robot order. Threads are started on the first call that
// splits (a run of a few robots never starts one); no allocation per call.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

namespace swarmbox {

class WorkerPool {
 public:
  /// A pool of `threads` threads in all, the caller's included (at least 1).
  explicit WorkerPool(int threads = 1);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int size() const { return threads_; }

  /// How many blocks for_blocks(n, min_block, ...) makes.
  std::size_t blocks(std::size_t n, std::size_t min_block) const;

  /// work(block, begin, end) over contiguous blocks covering [0, n); see the file comment. The
  /// first exception thrown by a block is rethrown here once every block has finished.
  template <class Work>
  void for_blocks(std::size_t n, std::size_t min_block, Work&& work) {
    const std::size_t count = blocks(n, min_block);
    if (count <= 1) {
      if (n > 0) work(std::size_t{0}, std::size_t{0}, n);
      return;
    }
    using Callable = std::remove_reference_t<Work>;
    Task task{const_cast<void*>(static_cast<const void*>(&work)),
              [](void* context, std::size_t block, std::size_t begin, std::size_t end) {
                (*static_cast<Callable*>(context))(block, begin, end);
              }};
    dispatch(task, n, count);
  }

 private:
  struct Task {
    void* context;
    void (*call)(void*, std::size_t, std::size_t, std::size_t);
  };
  void dispatch(const Task& task, std::size_t n, std::size_t count);
  void start();
  void serve(std::size_t worker);
  static void run_block(const Task& task, std::size_t n, std::size_t count, std::size_t block,
                        std::exception_ptr& error);

  int threads_;
  std::vector<std::thread> workers_;  // threads_ - 1 of them once started
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  Task task_{};
  std::size_t n_ = 0, count_ = 0;
  std::size_t generation_ = 0;  // one more per dispatch
  std::size_t pending_ = 0;     // blocks of this dispatch not finished by the workers
  bool stop_ = false;
  std::vector<std::exception_ptr> errors_;  // per block
};

}  // namespace swarmbox
