#include "pipeline/file_system.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

namespace sp {

std::string parentDir(const std::string& path) {
  auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string joinPath(const std::string& a, const std::string& b) {
  if (a.empty() || a == ".") return b;
  if (!b.empty() && b[0] == '/') return b;
  if (a.back() == '/') return a + b;
  return a + "/" + b;
}

std::string fileStem(const std::string& path) {
  auto slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  auto dot = name.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

std::string formatBytes(std::uint64_t bytes) {
  const char* units[] = {"bytes", "kB", "MB", "GB", "TB", "PB", "EB"};
  double v = static_cast<double>(bytes);
  int u = 0;
  while (v >= 1000 && u < 6) v /= 1000, ++u;
  char text[32];
  if (u == 0) std::snprintf(text, sizeof text, "%llu bytes", static_cast<unsigned long long>(bytes));
  else std::snprintf(text, sizeof text, v < 10 ? "%.1f %s" : "%.0f %s", v, units[u]);
  return text;
}

std::string readErrorReason(const Status& status, const std::string& path) {
  std::string prefix = "cannot read '" + path + "': ";
  const std::string& m = status.message();
  return m.compare(0, prefix.size(), prefix) == 0 ? m.substr(prefix.size()) : m;
}

Status fileTooLarge(const std::string& path, std::uint64_t size, std::uint64_t maxBytes) {
  return Status::ioError("cannot read '" + path + "': it is " + formatBytes(size) + "; the limit for this file is " +
                         formatBytes(maxBytes));
}

namespace {

// What a non-regular file is, for messages.
std::string fileKind(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

Status notRegular(const std::string& path, const std::string& kind) {
  return Status::ioError("cannot read '" + path + "': it is " + kind + ", not a regular file");
}

}  // namespace

// ---- RealFileSystem ----

StatusOr<std::string> RealFileSystem::readFile(const std::string& path, std::uint64_t maxBytes) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; fstat then refuses it.
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return Status::ioError("cannot read '" + path + "': " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    std::string why = std::strerror(errno);
    ::close(fd);
    return Status::ioError("cannot read '" + path + "': " + why);
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    return notRegular(path, fileKind(st.st_mode));
  }
  auto size = static_cast<std::uint64_t>(st.st_size);
  if (size > maxBytes) {
    ::close(fd);
    return fileTooLarge(path, size, maxBytes);
  }
  std::string bytes(static_cast<size_t>(size), '\0');
  size_t done = 0;
  // Reads to the end: the size fstat gave straight into place, then in small pieces while the
  // file goes on (one that grows meanwhile still stops past maxBytes).
  while (done <= maxBytes) {
    char more[4096];
    const bool inPlace = done < bytes.size();
    ssize_t n = inPlace ? ::read(fd, &bytes[done], bytes.size() - done) : ::read(fd, more, sizeof more);
    if (n < 0) {
      if (errno == EINTR) continue;
      std::string why = std::strerror(errno);
      ::close(fd);
      return Status::ioError("cannot read '" + path + "': " + why);
    }
    if (n == 0) break;
    if (!inPlace) bytes.append(more, static_cast<size_t>(n));
    done += static_cast<size_t>(n);
  }
  ::close(fd);
  if (done > maxBytes) return fileTooLarge(path, done, maxBytes);
  bytes.resize(done);
  return bytes;
}

Status RealFileSystem::writeFileAtomic(const std::string& path, const std::string& bytes) {
  return writeThroughTemp(path, bytes, true);
}

Status RealFileSystem::writeFileAtomicUnsynced(const std::string& path, const std::string& bytes) {
  return writeThroughTemp(path, bytes, false);
}

Status RealFileSystem::writeThroughTemp(const std::string& path, const std::string& bytes, bool synced) {
  std::string temp = path + kTempMarker + std::to_string(::getpid());
  int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return Status::ioError("cannot write '" + path + "': " + std::strerror(errno));
  size_t done = 0;
  while (done < bytes.size()) {
    ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      std::string why = std::strerror(errno);
      ::close(fd);
      ::unlink(temp.c_str());
      return Status::ioError("cannot write '" + path + "': " + why);
    }
    done += static_cast<size_t>(n);
  }
  if ((synced && ::fsync(fd) != 0) || ::close(fd) != 0) {
    std::string why = std::strerror(errno);
    ::unlink(temp.c_str());
    return Status::ioError("cannot write '" + path + "': " + why);
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    std::string why = std::strerror(errno);
    ::unlink(temp.c_str());
    return Status::ioError("cannot rename into '" + path + "': " + why);
  }
  return Status::ok();
}

bool RealFileSystem::exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

Status RealFileSystem::makeDirs(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) return Status::ioError("cannot create folder '" + path + "': " + ec.message());
  return Status::ok();
}

Status RealFileSystem::removeFile(const std::string& path) {
  if (::unlink(path.c_str()) != 0 && errno != ENOENT)
    return Status::ioError("cannot remove '" + path + "': " + std::strerror(errno));
  return Status::ok();
}

Status RealFileSystem::removeTree(const std::string& path) {
  std::error_code ec;
  std::filesystem::remove_all(path, ec);
  if (ec) return Status::ioError("cannot remove '" + path + "': " + ec.message());
  return Status::ok();
}

std::vector<std::string> RealFileSystem::listDir(const std::string& path) {
  std::vector<std::string> names;
  DIR* dir = ::opendir(path.c_str());
  if (!dir) return names;
  while (dirent* entry = ::readdir(dir)) {
    std::string name = entry->d_name;
    if (name != "." && name != "..") names.push_back(name);
  }
  ::closedir(dir);
  std::sort(names.begin(), names.end());
  return names;
}

std::optional<FileStat> RealFileSystem::statFile(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;
  FileStat out;
  out.size = static_cast<long long>(st.st_size);
  out.mtimeNs = static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec;
  out.inode = static_cast<unsigned long long>(st.st_ino);
  return out;
}

StatusOr<std::uint64_t> RealFileSystem::freeSpace(const std::string& path) {
  struct statvfs vfs {};
  if (::statvfs(path.c_str(), &vfs) != 0)
    return Status::ioError("cannot find the free space of '" + path + "': " + std::strerror(errno));
  return static_cast<std::uint64_t>(vfs.f_bavail) * static_cast<std::uint64_t>(vfs.f_frsize);
}

// ---- FakeFileSystem ----

StatusOr<std::string> FakeFileSystem::readFile(const std::string& path, std::uint64_t maxBytes) {
  auto special = specialFiles.find(path);
  if (special != specialFiles.end()) return notRegular(path, special->second);
  auto it = files.find(path);
  if (it == files.end()) {
    if (exists(path)) return notRegular(path, "a folder");
    return Status::ioError("cannot read '" + path + "': No such file or directory");
  }
  if (it->second.size() > maxBytes) return fileTooLarge(path, it->second.size(), maxBytes);
  return it->second;
}

StatusOr<std::uint64_t> FakeFileSystem::freeSpace(const std::string&) { return freeBytes; }

Status FakeFileSystem::writeFileAtomic(const std::string& path, const std::string& bytes) {
  if (crashCountdown_ > 0 && --crashCountdown_ == 0) {
    files[path + kTempMarker + "1"] = bytes.substr(0, bytes.size() / 2);
    return Status::interrupted("simulated crash while writing '" + path + "'");
  }
  files[path] = bytes;
  ++writes_;
  return Status::ok();
}

bool FakeFileSystem::exists(const std::string& path) {
  if (files.count(path) || specialFiles.count(path)) return true;
  std::string prefix = path + "/";
  auto it = files.lower_bound(prefix);
  return it != files.end() && it->first.compare(0, prefix.size(), prefix) == 0;
}

Status FakeFileSystem::makeDirs(const std::string&) { return Status::ok(); }

Status FakeFileSystem::removeFile(const std::string& path) {
  files.erase(path);
  return Status::ok();
}

Status FakeFileSystem::removeTree(const std::string& path) {
  std::string prefix = path + "/";
  for (auto it = files.begin(); it != files.end();) {
    if (it->first == path || it->first.compare(0, prefix.size(), prefix) == 0)
      it = files.erase(it);
    else
      ++it;
  }
  return Status::ok();
}

std::optional<FileStat> FakeFileSystem::statFile(const std::string& path) {
  auto it = files.find(path);
  if (it == files.end()) return std::nullopt;
  FileStat out;
  out.size = static_cast<long long>(it->second.size());
  out.mtimeNs = static_cast<long long>(std::hash<std::string>{}(it->second) >> 2);
  out.inode = std::hash<std::string>{}(path);
  return out;
}

std::vector<std::string> FakeFileSystem::listDir(const std::string& path) {
  std::vector<std::string> names;
  std::string prefix = path + "/";
  for (auto& [name, bytes] : files) {
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    std::string rest = name.substr(prefix.size());
    std::string first = rest.substr(0, rest.find('/'));
    if (names.empty() || names.back() != first) names.push_back(first);
  }
  return names;
}

}  // namespace sp
