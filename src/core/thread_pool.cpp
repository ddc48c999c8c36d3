#include "core/thread_pool.hpp"

namespace necksim {

ThreadPool::ThreadPool(unsigned threads) {
  for (unsigned t = 1; t < threads; ++t) workers_.emplace_back([this] { work(); });
}

ThreadPool::~ThreadPool() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    ++generation_;
  }
  start_.notify_all();
  for (auto& w : workers_) w.join();
}

void ThreadPool::drain() {
  for (std::size_t i = next_.fetch_add(1); i < n_; i = next_.fetch_add(1)) call_(ctx_, i);
}

void ThreadPool::dispatch(std::size_t n, void* ctx, Call call) {
  const std::lock_guard<std::mutex> run_lock(run_mutex_);
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    ctx_ = ctx;
    call_ = call;
    n_ = n;
    next_.store(0);
    busy_ = workers_.size();
    ++generation_;
  }
  start_.notify_all();
  drain();
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return busy_ == 0; });
}

void ThreadPool::work() {
  std::size_t seen = 0;
  while (true) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return generation_ != seen; });
      seen = generation_;
      if (stop_) return;
    }
    drain();
    bool last = false;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      last = --busy_ == 0;
    }
    if (last) done_.notify_one();
  }
}

}  // namespace necksim
