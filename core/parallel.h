// TBB's parallel algorithms for code whose results are used after them.
//
// When a parallel algorithm is cancelled (a task threw: a Ctrl-C polled by
// throwIfCancelled, a bad input found in one surface), TBB cancels the
// algorithms nested in its tasks too, and those return normally with part
// of their iterations never run. Code after a nested tbb::parallel_for
// would then read results that were never written. These wrappers throw
// Cancelled instead; the enclosing algorithm keeps its first exception
// and discards this one.
#pragma once

#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/task.h>

#include <utility>

#include "core/cancellation.h"
#include "core/parallel.h"

namespace isolux {

// Throws Cancelled if the task group this thread works for is cancelling.
inline void throwIfGroupCancelled() {
  if (tbb::is_current_task_group_canceling()) throw Cancelled();
}

// tbb::parallel_for with any of its argument lists.
template <class... Args>
void parallelFor(Args&&... args) {
  tbb::parallel_for(std::forward<Args>(args)...);
  throwIfGroupCancelled();
}

template <class... Functions>
void parallelInvoke(Functions&&... functions) {
  tbb::parallel_invoke(std::forward<Functions>(functions)...);
  throwIfGroupCancelled();
}

}  // namespace isolux
