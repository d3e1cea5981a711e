// WrittenHashes: what a stage says about the files it just wrote (each one's content hash and
// its stat right after the write), so the engine records their hashes without reading them
// back. A file changed since has another stat, and the engine reads it as usual.
#pragma once

#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "pipeline/file_system.h"

namespace sp {

class WrittenHashes {
 public:
  // Records that `path` now holds bytes whose hash is `hash`, with `stat` taken after the
  // write. Safe to call from several threads.
  void add(const std::string& path, const FileStat& stat, std::string hash);
  // The hash recorded for `path` when its stat is still `stat`.
  std::optional<std::string> find(const std::string& path, const FileStat& stat) const;

 private:
  struct Entry {
    FileStat stat;
    std::string hash;
  };
  mutable std::mutex mutex_;
  std::map<std::string, Entry> entries_;
};

// Writes `bytes` to `path` atomically (FileSystem::writeFileAtomic, waiting for the disk or
// not) and records its hash and stat in `written`: the one call for a stage that has the bytes
// in hand. Returns the hash.
StatusOr<std::string> writeFileAndRecordHash(FileSystem& fs, WrittenHashes& written, const std::string& path,
                                             const std::string& bytes, Durability durability = Durability::kSynced);

}  // namespace sp
