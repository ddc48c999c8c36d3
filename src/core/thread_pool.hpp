#pragma once
// A small pool of worker threads for the data-parallel loops inside step(): run(n, f) calls f(i)
// for every i in [0, n) on the workers and on the calling thread, and returns when all are done.
// Each index is a task with outputs of its own, which the caller then reduces in index order, so
// results do not depend on the number of threads (bitwise). The pool is made once per run (the
// State holds it) and run() allocates nothing: the task is passed as a pointer to the caller's
// callable, not as a std::function.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <thread>
#include <vector>

namespace necksim {

class ThreadPool {
 public:
  /// `threads` >= 1 in all, the calling thread included (threads - 1 workers).
  explicit ThreadPool(unsigned threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  [[nodiscard]] unsigned threads() const { return static_cast<unsigned>(workers_.size()) + 1; }

  /// f(i) for i in [0, n), in parallel; f must not throw. One caller at a time (a second waits).
  template <class F>
  void run(std::size_t n, F& f) {
    if (workers_.empty() || n < 2) {
      for (std::size_t i = 0; i < n; ++i) f(i);
      return;
    }
    dispatch(n, &f, [](void* c, std::size_t i) { (*static_cast<F*>(c))(i); });
  }

 private:
  using Call = void (*)(void*, std::size_t);
  void dispatch(std::size_t n, void* ctx, Call call);
  void work();   // worker loop
  void drain();  // take indices until none are left
  std::vector<std::thread> workers_;
  std::mutex run_mutex_;  // one run() at a time
  std::mutex mutex_;
  std::condition_variable start_, done_;
  std::size_t generation_ = 0;  // bumped per run: wakes the workers
  bool stop_ = false;
  // the current run
  void* ctx_ = nullptr;
  Call call_ = nullptr;
  std::size_t n_ = 0;
  std::atomic<std::size_t> next_{0};
  std::size_t busy_ = 0;  // workers still in the current run (guarded by mutex_)
};

}  // namespace necksim
