// FileSystem: the only way pipeline code touches files, so tests can use a fake.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/status.h"

namespace sp {

// Largest file readFile takes unless the caller names a smaller limit (a stage's own outputs).
inline constexpr std::uint64_t kMaxReadBytes = std::uint64_t{1} << 31;

// What a stat says of a regular file: enough to tell that it changed without reading it.
struct FileStat {
  long long size = 0;
  long long mtimeNs = 0;         // last modification, ns since the epoch
  unsigned long long inode = 0;  // a file replaced by a rename has a new inode

  bool operator==(const FileStat& o) const { return size == o.size && mtimeNs == o.mtimeNs && inode == o.inode; }
};

// Whether an atomic write waits for the disk (fsync) before it returns.
enum class Durability { kSynced, kUnsynced };

// Side effects on files, behind an interface (a real and a fake implementation).
class FileSystem {
 public:
  virtual ~FileSystem() = default;
  // Whole contents of a regular file of at most maxBytes. A folder, device, FIFO or socket, or
  // a larger file, is refused before anything is read; the message names the path and why.
  virtual StatusOr<std::string> readFile(const std::string& path, std::uint64_t maxBytes = kMaxReadBytes) = 0;
  // Writes to a temporary sibling and renames it into place: readers see the old file or the
  // new one, never a part.
  virtual Status writeFileAtomic(const std::string& path, const std::string& bytes) = 0;
  // As writeFileAtomic, without waiting for the disk (no fsync): for files that a power cut
  // may lose but a crash never leaves cut short, and that nothing trusts unread: the build log,
  // which a no-op build rewrites; the render stage's frames and their unit records, which are
  // hashed again before any reuse.
  virtual Status writeFileAtomicUnsynced(const std::string& path, const std::string& bytes) = 0;
  // True when a regular file or folder exists at path.
  virtual bool exists(const std::string& path) = 0;
  // Creates path and its parents.
  virtual Status makeDirs(const std::string& path) = 0;
  // Removes a file; no error when it does not exist.
  virtual Status removeFile(const std::string& path) = 0;
  // Removes a folder and everything under it; no error when it does not exist.
  virtual Status removeTree(const std::string& path) = 0;
  // Names (not paths) of the entries of a folder, sorted; empty when it does not exist.
  virtual std::vector<std::string> listDir(const std::string& path) = 0;
  // Size, modification time and inode of a regular file; nullopt when there is none.
  virtual std::optional<FileStat> statFile(const std::string& path) = 0;
  // Bytes free for an unprivileged writer on the file system that holds path (a folder).
  virtual StatusOr<std::uint64_t> freeSpace(const std::string& path) = 0;
};

// fs.writeFileAtomic or fs.writeFileAtomicUnsynced, as `durability` says.
inline Status writeFileAtomic(FileSystem& fs, const std::string& path, const std::string& bytes,
                              Durability durability) {
  return durability == Durability::kSynced ? fs.writeFileAtomic(path, bytes) : fs.writeFileAtomicUnsynced(path, bytes);
}

// The machine's file system (POSIX).
class RealFileSystem : public FileSystem {
 public:
  StatusOr<std::string> readFile(const std::string& path, std::uint64_t maxBytes = kMaxReadBytes) override;
  Status writeFileAtomic(const std::string& path, const std::string& bytes) override;
  Status writeFileAtomicUnsynced(const std::string& path, const std::string& bytes) override;
  bool exists(const std::string& path) override;
  Status makeDirs(const std::string& path) override;
  Status removeFile(const std::string& path) override;
  Status removeTree(const std::string& path) override;
  std::vector<std::string> listDir(const std::string& path) override;
  std::optional<FileStat> statFile(const std::string& path) override;
  StatusOr<std::uint64_t> freeSpace(const std::string& path) override;

 private:
  // Writes a temporary sibling (flushed to the disk when `synced`) and renames it into place.
  static Status writeThroughTemp(const std::string& path, const std::string& bytes, bool synced);
};

// An in-memory file system for tests. It can simulate a crash in the middle of a write.
class FakeFileSystem : public FileSystem {
 public:
  StatusOr<std::string> readFile(const std::string& path, std::uint64_t maxBytes = kMaxReadBytes) override;
  Status writeFileAtomic(const std::string& path, const std::string& bytes) override;
  // The same as writeFileAtomic here (no disk to wait for).
  Status writeFileAtomicUnsynced(const std::string& path, const std::string& bytes) override {
    return writeFileAtomic(path, bytes);
  }
  bool exists(const std::string& path) override;
  Status makeDirs(const std::string& path) override;
  Status removeFile(const std::string& path) override;
  Status removeTree(const std::string& path) override;
  std::vector<std::string> listDir(const std::string& path) override;
  // The fake's modification time changes with the content (as if every change were seen by
  // the clock), so edits through `files` are detected too.
  std::optional<FileStat> statFile(const std::string& path) override;
  StatusOr<std::uint64_t> freeSpace(const std::string& path) override;

  // The next `count`-th write (1 = the next one) dies after writing half its bytes to its temp
  // file, as a SIGKILL would: the temp file stays, the target is untouched.
  void crashOnWrite(int count) { crashCountdown_ = count; }
  // Number of completed writes so far.
  int writeCount() const { return writes_; }

  std::map<std::string, std::string> files;
  // Paths that are not regular files, and what they are ("a character device", "a FIFO").
  std::map<std::string, std::string> specialFiles;
  // What freeSpace reports.
  std::uint64_t freeBytes = std::uint64_t{1} << 40;

 private:
  int crashCountdown_ = 0;
  int writes_ = 0;
};

// Suffix that marks temporary files; a file whose name contains it is never a real output.
inline constexpr const char* kTempMarker = ".tmp.";

// Why readFile refused path, without the "cannot read 'path': " its message starts with.
std::string readErrorReason(const Status& status, const std::string& path);
// The size refusal readFile gives: "'path' is 3.2 GB; the limit for a file is 64 MB".
Status fileTooLarge(const std::string& path, std::uint64_t size, std::uint64_t maxBytes);
// "1.5 GB", "640 kB", "12 bytes": a byte count for messages.
std::string formatBytes(std::uint64_t bytes);

// The folder part of a path ("a/b/c" -> "a/b"; "c" -> ".").
std::string parentDir(const std::string& path);
// Joins two path parts with one slash.
std::string joinPath(const std::string& a, const std::string& b);
// The file name without folders and without its last extension ("a/b.yaml" -> "b").
std::string fileStem(const std::string& path);

}  // namespace sp
