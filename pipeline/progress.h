// Progress reporting for long stages: a bar on a terminal, plain lines otherwise.
#pragma once

#include <cstdio>
#include <memory>
#include <string>

namespace sp {

// Receives progress of one task at a time.
class Progress {
 public:
  virtual ~Progress() = default;
  // Starts a task of `total` steps.
  virtual void start(const std::string& label, long total) = 0;
  // Marks `done` of `total` steps complete.
  virtual void update(long done) = 0;
  // Ends the task.
  virtual void finish() = 0;
};

// Says nothing (tests, --quiet).
class SilentProgress : public Progress {
 public:
  void start(const std::string&, long) override {}
  void update(long) override {}
  void finish() override {}
};

// Writes to a stream: a redrawn bar when it is a terminal, a line per 10 % otherwise.
class StreamProgress : public Progress {
 public:
  StreamProgress(std::FILE* stream, bool terminal) : stream_(stream), terminal_(terminal) {}
  void start(const std::string& label, long total) override;
  void update(long done) override;
  void finish() override;

 private:
  std::FILE* stream_;
  bool terminal_;
  std::string label_;
  long total_ = 0;
  long done_ = 0;
  int lastDecile_ = -1;
  double startSeconds_ = 0;
};

// A StreamProgress on stderr, a bar when stderr is a terminal.
std::unique_ptr<Progress> makeStderrProgress();

}  // namespace sp
