// Runs independent units of work (one per actor, say) on up to `jobs` threads.
#pragma once

#include <functional>
#include <mutex>

#include "pipeline/progress.h"
#include "pipeline/status.h"

namespace sp {

// Calls work(i) for i in [0, count), at most `jobs` at a time (jobs <= 1: in order on this
// thread). Every unit runs even when another fails; the result is the error of the lowest
// failing index, so what is reported does not depend on the threads' timing.
Status forEachInParallel(size_t count, int jobs, const std::function<Status(size_t)>& work);

// Forwards update() from several threads to one Progress task, counting completed steps.
class SharedProgress {
 public:
  SharedProgress(Progress& progress, const std::string& label, long total);
  ~SharedProgress();
  // One more step is done.
  void step();

 private:
  Progress& progress_;
  std::mutex mutex_;
  long done_ = 0;
};

}  // namespace sp
