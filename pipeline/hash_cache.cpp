#include "pipeline/hash_cache.h"

#include <nlohmann/json.hpp>

#include "pipeline/hash.h"

namespace sp {

namespace {

constexpr const char* kFormat = "shadowplay-hash-cache/1";

}  // namespace

HashCache::HashCache(FileSystem& fs, std::string cachePath) : fs_(fs), cachePath_(std::move(cachePath)) {
  const std::optional<FileStat> own = fs_.statFile(cachePath_);
  if (!own) return;
  auto text = fs_.readFile(cachePath_);
  if (!text.isOk()) return;
  auto j = nlohmann::json::parse(*text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("format", "") != kFormat || !j.contains("files") ||
      !j["files"].is_object())
    return;
  for (auto& [path, e] : j["files"].items()) {
    if (!e.is_array() || e.size() != 4 || !e[3].is_string()) continue;
    Entry entry;
    entry.stat.size = e[0].get<long long>();
    entry.stat.mtimeNs = e[1].get<long long>();
    entry.stat.inode = e[2].get<unsigned long long>();
    entry.hash = e[3].get<std::string>();
    if (entry.stat.mtimeNs >= own->mtimeNs) continue;  // racily clean: check it again
    entries_[path] = std::move(entry);
  }
}

StatusOr<std::string> HashCache::hashFile(const std::string& path, const WrittenHashes* written) {
  used_[path] = true;
  const std::optional<FileStat> stat = fs_.statFile(path);
  if (stat) {
    auto it = entries_.find(path);
    if (it != entries_.end() && it->second.stat == *stat) return it->second.hash;
    if (std::optional<std::string> told = written ? written->find(path, *stat) : std::nullopt) {
      entries_[path] = Entry{*stat, *told};
      dirty_ = true;
      return *told;
    }
  }
  auto bytes = fs_.readFile(path);
  if (!bytes.isOk()) return bytes.status();
  ++filesHashed_;
  std::string hash = sha256Hex(*bytes);
  // The stat taken before the read: a write during the read changes the mtime, so the entry
  // then fails to match next time and the file is read again.
  if (stat) {
    entries_[path] = Entry{*stat, hash};
    dirty_ = true;
  }
  return hash;
}

Status HashCache::save() {
  if (!dirty_ && used_.size() == entries_.size()) return Status::ok();
  nlohmann::json files = nlohmann::json::object();
  for (auto& [path, e] : entries_)
    if (used_.count(path)) files[path] = {e.stat.size, e.stat.mtimeNs, e.stat.inode, e.hash};
  nlohmann::json j = {{"format", kFormat}, {"files", files}};
  SP_RETURN_IF_ERROR(fs_.writeFileAtomic(cachePath_, j.dump() + "\n"));
  dirty_ = false;
  return Status::ok();
}

}  // namespace sp
