// Content hashes of files, remembered with each file's size, modification time and inode, so
// that a freshness check reads only the files whose stat changed (the stat cache of ninja and
// Bazel). An entry whose mtime is not older than the cache file itself is not trusted when the
// cache is loaded: the file may have changed again within the same clock tick (git's "racily
// clean" entries), so it is read and hashed once more.
#pragma once

#include <map>
#include <string>

#include "pipeline/file_system.h"
#include "pipeline/status.h"
#include "pipeline/written_hashes.h"

namespace sp {

class HashCache {
 public:
  // Loads the cache kept at `cachePath` (none yet, or unreadable: starts empty).
  HashCache(FileSystem& fs, std::string cachePath);

  // Lower-case hex SHA-256 of the file's bytes; reads the file only when its stat is not the
  // one recorded with its hash, nor the one `written` holds for it (a stage that wrote the
  // file said what it hashes to). An error when the file is missing or unreadable.
  StatusOr<std::string> hashFile(const std::string& path, const WrittenHashes* written = nullptr);

  // Writes the cache (atomically) when an entry was added or changed since it was loaded;
  // only the files asked for since then are kept.
  Status save();

  // Files read and hashed since the cache was loaded (the rest were answered from stats).
  long filesHashed() const { return filesHashed_; }

 private:
  struct Entry {
    FileStat stat;
    std::string hash;
  };
  FileSystem& fs_;
  std::string cachePath_;
  std::map<std::string, Entry> entries_;
  std::map<std::string, bool> used_;  // paths asked for since loading: only they are saved
  bool dirty_ = false;
  long filesHashed_ = 0;
};

}  // namespace sp
