#include "pipeline/written_hashes.h"

#include "pipeline/hash.h"

namespace sp {

void WrittenHashes::add(const std::string& path, const FileStat& stat, std::string hash) {
  std::lock_guard<std::mutex> lock(mutex_);
  entries_[path] = Entry{stat, std::move(hash)};
}

std::optional<std::string> WrittenHashes::find(const std::string& path, const FileStat& stat) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = entries_.find(path);
  if (it == entries_.end() || !(it->second.stat == stat)) return std::nullopt;
  return it->second.hash;
}

StatusOr<std::string> writeFileAndRecordHash(FileSystem& fs, WrittenHashes& written, const std::string& path,
                                             const std::string& bytes, Durability durability) {
  SP_RETURN_IF_ERROR(writeFileAtomic(fs, path, bytes, durability));
  std::string hash = sha256Hex(bytes);
  if (std::optional<FileStat> stat = fs.statFile(path)) written.add(path, *stat, hash);
  return hash;
}

}  // namespace sp
