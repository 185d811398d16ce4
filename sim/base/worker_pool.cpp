#include "sim/base/worker_pool.hpp"

#include <algorithm>
#include <cstdlib>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace swarmbox {

template <class Ready>
void WorkerPool::spin(Ready&& ready) const {
  if (spin_.count() <= 0) return;
  using Clock = std::chrono::steady_clock;
  const Clock::time_point until = Clock::now() + spin_;
  for (;;) {
    for (int k = 0; k < 16; ++k) {
      if (ready()) return;
#if defined(__x86_64__) || defined(__i386__)
      _mm_pause();
#endif
    }
    if (Clock::now() >= until) return;
    // Let a thread this one keeps off its core run (a loaded machine: the other may be the one
    // whose work this waits for).
    std::this_thread::yield();
  }
}

WorkerPool::WorkerPool(int threads) : threads_(std::max(1, threads)) {
  if (const char* text = std::getenv("SWARMBOX_SPIN_US")) {
    char* end = nullptr;
    const long us = std::strtol(text, &end, 10);
    if (end != text && *end == '\0' && us >= 0) spin_ = std::chrono::microseconds(us);
  }
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    update_work();
  }
  wake_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

std::size_t WorkerPool::blocks(std::size_t n, std::size_t min_block) const {
  const std::size_t most = n / std::max<std::size_t>(1, min_block);
  const auto threads = static_cast<std::size_t>(threads_);
  if (most < threads) return std::max<std::size_t>(1, most);
  // A whole number of blocks per thread (3 equal blocks on 2 threads would leave one thread two
  // of them), at most max_blocks().
  return std::min(max_blocks(), threads * (most / threads));
}

void WorkerPool::start() {
  errors_.resize(max_blocks());
  workers_.reserve(static_cast<std::size_t>(threads_ - 1));
  for (int w = 1; w < threads_; ++w) workers_.emplace_back([this] { serve(); });
}

void WorkerPool::run_block(const Task& task, std::size_t n, std::size_t count, std::size_t block,
                           std::exception_ptr& error) {
  const std::size_t size = (n + count - 1) / count;
  const std::size_t begin = std::min(n, block * size), end = std::min(n, begin + size);
  try {
    if (begin < end) task.call(task.context, block, begin, end);
  } catch (...) {
    error = std::current_exception();
  }
}

bool WorkerPool::claim(std::size_t& block, Task& task, std::size_t& n, std::size_t& count) {
  if (next_ >= count_) return false;
  block = next_++;
  update_work();
  task = task_;
  n = n_;
  count = count_;
  return true;
}

void WorkerPool::finish_block() {
  bool last = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    last = --unfinished_ == 0;
  }
  if (last) done_.notify_all();
}

void WorkerPool::dispatch(const Task& task, std::size_t n, std::size_t count) {
  if (workers_.empty()) start();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = task;
    n_ = n;
    count_ = count;
    next_ = 1;  // block 0 is the caller's
    unfinished_ = count;
    update_work();
  }
  wake_.notify_all();
  run_block(task, n, count, 0, errors_[0]);
  finish_block();
  // Then every block no worker has taken (one may be busy beside the caller).
  for (;;) {
    std::size_t block = 0, bn = 0, bcount = 0;
    Task claimed{};
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!claim(block, claimed, bn, bcount)) break;
    }
    run_block(claimed, bn, bcount, block, errors_[block]);
    finish_block();
  }
  spin([this] { return unfinished_.load(std::memory_order_acquire) == 0; });
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return unfinished_ == 0; });
    count_ = 0;  // nothing left to claim
    next_ = 0;
    update_work();
  }
  for (std::size_t b = 0; b < count; ++b)
    if (errors_[b]) {
      std::exception_ptr error = errors_[b];
      for (std::exception_ptr& e : errors_) e = nullptr;
      std::rethrow_exception(error);
    }
}

void WorkerPool::post(const Task& task) {
  beside_posted_ = true;
  if (threads_ <= 1) {  // no worker: now, on the caller's thread
    try {
      task.call(task.context, 0, 0, 0);
    } catch (...) {
      beside_error_ = std::current_exception();
    }
    return;
  }
  if (workers_.empty()) start();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    beside_ = task;
    beside_waiting_ = true;
    update_work();
  }
  wake_.notify_one();
}

void WorkerPool::join_beside() {
  if (!beside_posted_) return;
  beside_posted_ = false;
  std::exception_ptr error;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return !beside_waiting_ && !beside_running_; });
    error = beside_error_;
    beside_error_ = nullptr;
  }
  if (error) std::rethrow_exception(error);
}

void WorkerPool::serve() {
  for (;;) {
    std::size_t block = 0, n = 0, count = 0;
    Task task{};
    bool job = false;
    spin([this] { return work_.load(std::memory_order_acquire); });
    {
      std::unique_lock<std::mutex> lock(mutex_);
      // A block of the current dispatch first (the caller waits for those), else the job beside.
      wake_.wait(lock, [&] { return stop_ || next_ < count_ || beside_waiting_; });
      if (stop_) return;
      if (!claim(block, task, n, count)) {
        task = beside_;
        beside_waiting_ = false;
        update_work();
        beside_running_ = true;
        job = true;
      }
    }
    if (!job) {
      run_block(task, n, count, block, errors_[block]);
      finish_block();
      continue;
    }
    std::exception_ptr error;
    try {
      task.call(task.context, 0, 0, 0);
    } catch (...) {
      error = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      beside_running_ = false;
      beside_error_ = error;
    }
    done_.notify_all();
  }
}

}  // namespace swarmbox
