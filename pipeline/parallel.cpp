#include "pipeline/parallel.h"

#include <atomic>
#include <thread>
#include <vector>

namespace sp {

Status forEachInParallel(size_t count, int jobs, const std::function<Status(size_t)>& work) {
  std::vector<Status> results(count, Status::ok());
  const size_t threads = std::min(count, static_cast<size_t>(std::max(1, jobs)));
  if (threads <= 1) {
    for (size_t i = 0; i < count; ++i) results[i] = work(i);
  } else {
    std::atomic<size_t> next{0};
    std::vector<std::thread> pool;
    for (size_t t = 0; t < threads; ++t)
      pool.emplace_back([&] {
        for (size_t i = next++; i < count; i = next++) results[i] = work(i);
      });
    for (std::thread& thread : pool) thread.join();
  }
  for (Status& result : results)
    if (!result.isOk()) return result;
  return Status::ok();
}

SharedProgress::SharedProgress(Progress& progress, const std::string& label, long total) : progress_(progress) {
  progress_.start(label, total);
}

SharedProgress::~SharedProgress() { progress_.finish(); }

void SharedProgress::step() {
  std::lock_guard<std::mutex> lock(mutex_);
  progress_.update(++done_);
}

}  // namespace sp
