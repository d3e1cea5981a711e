// QuietStderr: silences the process's stderr for its lifetime, for libraries (libpng, FFmpeg
// through OpenCV) that print their own warnings where only main may print. Not thread-safe:
// use it only where one thread runs.
#pragma once

namespace sp {

class QuietStderr {
 public:
  QuietStderr();
  ~QuietStderr();
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  int saved_ = -1;
};

}  // namespace sp
