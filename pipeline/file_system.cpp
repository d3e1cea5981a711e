#include "pipeline/file_system.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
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

// ---- RealFileSystem ----

StatusOr<std::string> RealFileSystem::readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::ioError("cannot read '" + path + "': " + std::strerror(errno));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) return Status::ioError("error reading '" + path + "'");
  return buffer.str();
}

Status RealFileSystem::writeFileAtomic(const std::string& path, const std::string& bytes) {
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
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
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

// ---- FakeFileSystem ----

StatusOr<std::string> FakeFileSystem::readFile(const std::string& path) {
  auto it = files.find(path);
  if (it == files.end()) return Status::ioError("cannot read '" + path + "': No such file or directory");
  return it->second;
}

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
  if (files.count(path)) return true;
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
