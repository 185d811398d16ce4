// WorkerPool: a few threads kept for the whole run, so a stage that splits its robots over both
// cores (the ray scan, the k-nearest graph, the law evaluation) costs one wake-up per step
// instead of starting threads. for_blocks(n, min_block, work) cuts [0, n) into contiguous blocks
// (the same number for every thread, at most kBlocksPerThread, none smaller than min_block; fewer
// blocks than threads when n is too small for one each) and calls work(block, begin, end) for
// each; the calling thread runs block 0 and then any block no worker has taken yet, and each
// worker takes the next untaken block until none is left, so a worker busy elsewhere (beside(),
// below) never makes the caller wait, and one woken late still takes its share. It returns when
// all are done. A block's index and bounds depend only on n, min_block and the pool's size, and
// every work item writes only its own robots' outputs, so the results never depend on the thread
// count or on which thread ran a block: reductions over robots are done by the caller afterwards,
// in robot (block) order. Threads are started on the first call that splits (a run of a few
// robots never starts one); no allocation per call.
//
// Waking a sleeping thread costs ~6-15 us here (a futex round trip, on a VM an IPI too), and a
// step splits six times or more. The environment variable SWARMBOX_SPIN_US=N makes a worker that
// runs out of work spin up to N microseconds (pause, then yield) for the next split before it
// sleeps, and the caller as long for the last block (a split: ~6 us -> 0.2 us in a
// microbenchmark). Off by default (0: sleep at once): on a busy machine a spinning worker takes
// the core another process needs, and runs got slower, not faster (1.25-1.35x beside a two-job
// compile, even with a spin adapted to the gaps between splits; docs/performance.md, session
// 10). Only the waiting changes; which block runs where never matters.
//
// beside(work) hands one job to a worker to run while the caller goes on (the record stage's file
// writing while the main thread runs Box2D's single-threaded step); join_beside() waits for it
// and rethrows what it threw. With one thread the job runs at once, inside beside(). At most one
// job is outstanding; the caller keeps `work` and everything it reads alive and unchanged until
// join_beside().
#pragma once

#include <atomic>
#include <chrono>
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

  /// The most blocks for_blocks makes (for per-block scratch): kBlocksPerThread per thread, or
  /// 1 for a pool of one thread.
  std::size_t max_blocks() const {
    return threads_ <= 1 ? 1 : static_cast<std::size_t>(threads_) * kBlocksPerThread;
  }

  /// How many blocks for_blocks(n, min_block, ...) makes.
  std::size_t blocks(std::size_t n, std::size_t min_block) const;

  /// work(block, begin, end) over contiguous blocks covering [0, n); see the file comment. The
  /// first exception thrown by a block (in block order) is rethrown here once every block has
  /// finished.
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

  /// Starts work() on a worker beside the caller (see the file comment); with one thread runs it
  /// now. Only one job at a time: call join_beside() before the next.
  template <class Work>
  void beside(Work& work) {
    using Callable = std::remove_reference_t<Work>;
    post(Task{static_cast<void*>(&work), [](void* context, std::size_t, std::size_t, std::size_t) {
                (*static_cast<Callable*>(context))();
              }});
  }
  /// Waits for the job beside() started (nothing if none) and rethrows its exception.
  void join_beside();
  /// A job is outstanding (started and not yet joined).
  bool beside_pending() const { return beside_posted_; }

 private:
  struct Task {
    void* context;
    void (*call)(void*, std::size_t, std::size_t, std::size_t);
  };
  void dispatch(const Task& task, std::size_t n, std::size_t count);
  void post(const Task& task);
  void start();
  void serve();
  /// Claims the next untaken block of the current dispatch (lock held); false if none.
  bool claim(std::size_t& block, Task& task, std::size_t& n, std::size_t& count);
  void finish_block();  // one block of the current dispatch is done
  static void run_block(const Task& task, std::size_t n, std::size_t count, std::size_t block,
                        std::exception_ptr& error);

  /// Blocks per thread in a split: a worker woken late, or busy a while with the job beside,
  /// still finds blocks left to take, so the two threads end a split together instead of the
  /// caller running both halves.
  static constexpr std::size_t kBlocksPerThread = 4;
  /// How long a thread spins for work (a worker) or for the last block (the caller) before it
  /// sleeps on the condition variable, unless SWARMBOX_SPIN_US says otherwise.
  static constexpr std::chrono::microseconds kSpin{0};
  /// Spins until ready() or spin_ has passed.
  template <class Ready>
  void spin(Ready&& ready) const;
  /// work_ from the state (lock held): a block to claim, a job beside waiting, or stop.
  void update_work() {
    work_.store(stop_ || next_ < count_ || beside_waiting_, std::memory_order_release);
  }

  int threads_;
  std::chrono::microseconds spin_ = kSpin;
  std::vector<std::thread> workers_;  // threads_ - 1 of them once started
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  // The current dispatch (under mutex_; the atomics are read without it only to end a spin).
  Task task_{};
  std::size_t n_ = 0, count_ = 0;
  std::size_t next_ = 0;                    // its first block not yet taken
  std::atomic<std::size_t> unfinished_{0};  // its blocks not yet finished
  std::atomic<bool> work_{false};           // update_work()
  bool stop_ = false;
  std::vector<std::exception_ptr> errors_;  // per block
  // The job beside the caller (under mutex_, except beside_posted_: the caller's own).
  Task beside_{};
  bool beside_waiting_ = false;  // posted, no worker took it yet
  bool beside_running_ = false;  // a worker runs it
  bool beside_posted_ = false;
  std::exception_ptr beside_error_;
};

/// pool->for_blocks(n, min_block, work), or work(0, 0, n) on the calling thread when there is no
/// pool (a stage run without one, e.g. a single-threaded run or a test).
template <class Work>
void for_blocks(WorkerPool* pool, std::size_t n, std::size_t min_block, Work&& work) {
  if (pool)
    pool->for_blocks(n, min_block, work);
  else
    work(std::size_t{0}, std::size_t{0}, n);
}

}  // namespace swarmbox
