// UnitCache: caching finer than a stage — one planning phase, one frame. Each unit's output
// has a record <outDir>/.units/<stage>/<unit> with the unit's key and the output's hash, so a
// stage that is stopped half-way resumes from the units it finished.
#pragma once

#include <string>

#include "pipeline/file_system.h"

namespace sp {

class UnitCache {
 public:
  UnitCache(FileSystem& fs, std::string outDir, std::string stage);

  // True when `unit` was recorded with `key` and its output (relative to outDir) still has the
  // recorded content.
  bool fresh(const std::string& unit, const std::string& key, const std::string& output);
  // Records a unit whose output was just written (read back to hash it).
  Status record(const std::string& unit, const std::string& key, const std::string& output);
  // Records a unit whose output was just written with bytes of hash `outputHash`. The record
  // may go unsynced: fresh() trusts no record without hashing the output again.
  Status recordHash(const std::string& unit, const std::string& key, const std::string& outputHash,
                    Durability durability = Durability::kSynced);

 private:
  std::string recordPath(const std::string& unit) const;

  FileSystem& fs_;
  std::string outDir_;
  std::string stage_;
};

}  // namespace sp
