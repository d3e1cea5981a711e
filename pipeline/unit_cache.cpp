#include "pipeline/unit_cache.h"

#include "pipeline/hash.h"

namespace sp {

UnitCache::UnitCache(FileSystem& fs, std::string outDir, std::string stage)
    : fs_(fs), outDir_(std::move(outDir)), stage_(std::move(stage)) {}

std::string UnitCache::recordPath(const std::string& unit) const {
  return joinPath(outDir_, ".units/" + stage_ + "/" + unit);
}

bool UnitCache::fresh(const std::string& unit, const std::string& key, const std::string& output) {
  auto record = fs_.readFile(recordPath(unit));
  if (!record.isOk()) return false;
  auto bytes = fs_.readFile(joinPath(outDir_, output));
  if (!bytes.isOk()) return false;
  return *record == key + "\n" + sha256Hex(*bytes) + "\n";
}

Status UnitCache::record(const std::string& unit, const std::string& key, const std::string& output) {
  auto bytes = fs_.readFile(joinPath(outDir_, output));
  if (!bytes.isOk()) return bytes.status();
  return recordHash(unit, key, sha256Hex(*bytes));
}

Status UnitCache::recordHash(const std::string& unit, const std::string& key, const std::string& outputHash,
                             Durability durability) {
  SP_RETURN_IF_ERROR(fs_.makeDirs(parentDir(recordPath(unit))));
  return writeFileAtomic(fs_, recordPath(unit), key + "\n" + outputHash + "\n", durability);
}

}  // namespace sp
