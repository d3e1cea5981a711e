#include "pipeline/written_frames.h"

#include <unistd.h>

#include <algorithm>

namespace sp {

size_t WrittenFrames::defaultBudget() {
  constexpr size_t kMost = size_t{1} << 30;
  long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || pageSize <= 0) return kMost;
  return std::min(kMost, static_cast<size_t>(pages) / 8 * static_cast<size_t>(pageSize));
}

bool WrittenFrames::add(const std::string& path, const FileStat& stat, FramePixels pixels) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto old = entries_.find(path);
  size_t freed = old == entries_.end() ? 0 : old->second.pixels.rgb.size();
  if (held_ - freed + pixels.rgb.size() > budget_) return false;
  held_ = held_ - freed + pixels.rgb.size();
  entries_[path] = Entry{stat, std::move(pixels)};
  return true;
}

std::optional<FramePixels> WrittenFrames::take(const std::string& path, const FileStat& stat) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = entries_.find(path);
  if (it == entries_.end()) return std::nullopt;
  FramePixels pixels = std::move(it->second.pixels);
  bool same = it->second.stat == stat;
  held_ -= pixels.rgb.size();
  entries_.erase(it);  // a stale entry is of no further use either
  if (!same) return std::nullopt;
  ++taken_;
  return pixels;
}

bool WrittenFrames::hasRoomFor(size_t bytes) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return held_ + bytes <= budget_;
}

size_t WrittenFrames::bytesHeld() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return held_;
}

size_t WrittenFrames::taken() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return taken_;
}

}  // namespace sp
