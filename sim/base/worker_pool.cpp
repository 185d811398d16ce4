#include "sim/base/worker_pool.hpp"

#include <algorithm>

namespace swarmbox {

WorkerPool::WorkerPool(int threads) : threads_(std::max(1, threads)) {}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

std::size_t WorkerPool::blocks(std::size_t n, std::size_t min_block) const {
  const std::size_t most = n / std::max<std::size_t>(1, min_block);
  return std::max<std::size_t>(1, std::min(static_cast<std::size_t>(threads_), most));
}

void WorkerPool::start() {
  errors_.resize(static_cast<std::size_t>(threads_));
  workers_.reserve(static_cast<std::size_t>(threads_ - 1));
  for (int w = 1; w < threads_; ++w)
    workers_.emplace_back([this, w] { serve(static_cast<std::size_t>(w)); });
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

void WorkerPool::dispatch(const Task& task, std::size_t n, std::size_t count) {
  if (workers_.empty()) start();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = task;
    n_ = n;
    count_ = count;
    pending_ = count - 1;
    ++generation_;
  }
  wake_.notify_all();
  run_block(task, n, count, 0, errors_[0]);
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return pending_ == 0; });
  }
  for (std::size_t b = 0; b < count; ++b)
    if (errors_[b]) {
      std::exception_ptr error = errors_[b];
      for (std::exception_ptr& e : errors_) e = nullptr;
      std::rethrow_exception(error);
    }
}

void WorkerPool::serve(std::size_t worker) {
  std::size_t seen = 0;
  for (;;) {
    Task task{};
    std::size_t n = 0, count = 0;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      task = task_;
      n = n_;
      count = count_;
    }
    if (worker >= count) continue;  // this dispatch has fewer blocks than threads
    run_block(task, n, count, worker, errors_[worker]);
    bool last = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      last = --pending_ == 0;
    }
    if (last) done_.notify_one();
  }
}

}  // namespace swarmbox
