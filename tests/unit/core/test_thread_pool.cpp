// The pool behind simulation.threads: every index runs exactly once per run(), on however many
// threads, the caller's results do not depend on their number, and runs follow each other
// without loss (many short runs, as one per time step).
#include <gtest/gtest.h>

#include <vector>

#include "core/thread_pool.hpp"

using namespace necksim;

TEST(ThreadPool, EveryIndexOnceAndTheSameResultsForAnyNumberOfThreads) {
  for (const unsigned threads : {1u, 2u, 3u, 8u}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    std::vector<int> hits(1000, 0);
    std::vector<double> out(1000, 0.0);
    auto task = [&](std::size_t i) {
      ++hits[i];
      double x = 0;
      for (std::size_t k = 0; k <= i; ++k) x += 1.0 / static_cast<double>(k + 1);
      out[i] = x;
    };
    pool.run(hits.size(), task);
    double sum = 0;  // reduced by the caller in index order
    for (std::size_t i = 0; i < hits.size(); ++i) {
      EXPECT_EQ(hits[i], 1) << i;
      sum += out[i];
    }
    double ref = 0;
    for (std::size_t i = 0; i < hits.size(); ++i) {
      double x = 0;
      for (std::size_t k = 0; k <= i; ++k) x += 1.0 / static_cast<double>(k + 1);
      ref += x;
    }
    EXPECT_EQ(sum, ref) << threads << " threads";
  }
}

TEST(ThreadPool, ManyShortRunsInARow) {
  ThreadPool pool(2);
  std::vector<long> acc(4, 0);
  auto task = [&](std::size_t i) { acc[i] += static_cast<long>(i) + 1; };
  for (int step = 0; step < 20000; ++step) pool.run(acc.size(), task);
  for (std::size_t i = 0; i < acc.size(); ++i) EXPECT_EQ(acc[i], 20000L * static_cast<long>(i + 1));
  pool.run(0, task);  // nothing to do: returns
}
