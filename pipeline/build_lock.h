// BuildLock: one build per output folder at a time (flock on <outDir>/.lock).
#pragma once

#include <string>

#include "pipeline/status.h"

namespace sp {

// Holds an exclusive lock on a scene's output folder for its lifetime.
class BuildLock {
 public:
  BuildLock() = default;
  BuildLock(const BuildLock&) = delete;
  BuildLock& operator=(const BuildLock&) = delete;
  ~BuildLock();

  // Takes the lock. When another build holds it: waits if `wait`, and calls `onWait` with that
  // build's pid first; otherwise fails with a message naming it.
  Status acquire(const std::string& outDir, bool wait, void (*onWait)(const std::string&) = nullptr);
  // Releases the lock early.
  void release();
  bool held() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

}  // namespace sp
