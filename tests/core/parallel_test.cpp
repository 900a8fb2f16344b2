// core/parallel.h: a nested parallel loop of a cancelled task group throws
// instead of returning with iterations never run.
#include "core/parallel.h"

#include <gtest/gtest.h>
#include <tbb/blocked_range.h>
#include <tbb/task_group.h>

#include <atomic>

namespace isolux {
namespace {

// What a sibling task's exception (or a Ctrl-C polled in one) does to the
// group: cancels it while other tasks of it are running.
template <class Body>
void inCancelledGroup(Body body) {
  tbb::task_group_context group;
  tbb::parallel_for(
      tbb::blocked_range<int>(0, 1),
      [&](const tbb::blocked_range<int>&) {
        group.cancel_group_execution();
        body();
      },
      group);
}

TEST(Parallel, PlainTbbLoopsOfACancelledGroupSkipTheirWork) {
  // The hazard itself, so that the test below means something: TBB returns
  // normally with the work undone.
  inCancelledGroup([] {
    std::atomic<int> ran{0};
    tbb::parallel_for(0, 1000, [&](int) { ++ran; });
    EXPECT_LT(ran.load(), 1000);
  });
}

TEST(Parallel, NestedLoopsOfACancelledGroupThrowCancelled) {
  inCancelledGroup([] {
    std::atomic<int> ran{0};
    EXPECT_THROW(parallelFor(0, 1000, [&](int) { ++ran; }), Cancelled);
    EXPECT_THROW(parallelInvoke([&] { ++ran; }, [&] { ++ran; }), Cancelled);
  });
}

TEST(Parallel, LoopsOutsideACancelledGroupRunEveryIteration) {
  std::atomic<int> ran{0};
  parallelFor(0, 1000, [&](int) { ++ran; });
  parallelFor(tbb::blocked_range<int>(0, 1000, 16),
              [&](const tbb::blocked_range<int>& r) { ran += static_cast<int>(r.size()); });
  EXPECT_EQ(ran.load(), 2000);
}

}  // namespace
}  // namespace isolux
