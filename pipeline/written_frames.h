// WrittenFrames: the pixels of the frame images a stage wrote in this build, kept in memory up
// to a byte budget, so that a later stage of the same build reads them without decoding the
// files again (issue 18: the encode stage spent 2 s of a cold build's CPU inflating the render
// stage's PNGs). The files stay the stages' interface: an entry is keyed, as WrittenHashes is,
// by the file's path and its stat right after the write, and it holds exactly what decoding
// that file gives. A file changed since has another stat, and the reader decodes it as usual.
#pragma once

#include <cstddef>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/file_system.h"

namespace sp {

// An 8-bit RGB image, top row first, rows packed (3 * width bytes each).
struct FramePixels {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> rgb;
};

class WrittenFrames {
 public:
  // Keeps at most `budgetBytes` of pixels at a time.
  explicit WrittenFrames(size_t budgetBytes = defaultBudget()) : budget_(budgetBytes) {}

  // The default budget: 1 GiB, or an eighth of this machine's memory when that is less
  // (a 720p frame takes 2.8 MB: the bridge's 251 frames fit).
  static size_t defaultBudget();

  // Keeps `pixels` as the contents of `path`, whose stat after the write is `stat`; false
  // (nothing kept) when they would pass the budget. Safe to call from several threads.
  bool add(const std::string& path, const FileStat& stat, FramePixels pixels);
  // Hands over and forgets the pixels kept for `path` when its stat is still `stat`.
  std::optional<FramePixels> take(const std::string& path, const FileStat& stat);

  // Whether `bytes` more would fit the budget now (to skip making pixels that add() refuses).
  bool hasRoomFor(size_t bytes) const;
  size_t bytesHeld() const;
  // How many entries take() has handed over.
  size_t taken() const;

 private:
  struct Entry {
    FileStat stat;
    FramePixels pixels;
  };
  const size_t budget_;
  mutable std::mutex mutex_;
  std::map<std::string, Entry> entries_;
  size_t held_ = 0;
  size_t taken_ = 0;
};

}  // namespace sp
