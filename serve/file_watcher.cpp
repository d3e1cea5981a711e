#include "serve/file_watcher.h"

#include <limits.h>
#include <poll.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>

namespace sp {

namespace {

constexpr uint32_t kChangeEvents = IN_CLOSE_WRITE | IN_MOVED_TO | IN_CREATE | IN_DELETE | IN_MODIFY | IN_ATTRIB;

std::string absolute(const std::string& path) {
  std::error_code ec;
  auto p = std::filesystem::absolute(path, ec).lexically_normal();
  return ec ? path : p.string();
}

}  // namespace

FileWatcher::FileWatcher() : fd_(::inotify_init1(IN_NONBLOCK | IN_CLOEXEC)) {}

FileWatcher::~FileWatcher() {
  if (fd_ >= 0) ::close(fd_);
}

void FileWatcher::watch(const std::vector<std::string>& paths) {
  if (fd_ < 0) return;
  for (auto& [w, folder] : folders_) ::inotify_rm_watch(fd_, w);
  folders_.clear();
  files_.clear();
  std::set<std::string> folders;
  for (auto& p : paths) {
    std::string file = absolute(p);
    files_.insert(file);
    folders.insert(std::filesystem::path(file).parent_path().string());
  }
  for (auto& folder : folders) {
    int w = ::inotify_add_watch(fd_, folder.c_str(), kChangeEvents);
    if (w >= 0) folders_[w] = folder;
  }
}

bool FileWatcher::waitForChange(int timeoutMs) {
  if (fd_ < 0) return false;
  bool changed = false;
  int wait = timeoutMs;
  alignas(inotify_event) char buffer[16 * (sizeof(inotify_event) + NAME_MAX + 1)];
  for (;;) {
    pollfd pfd{fd_, POLLIN, 0};
    if (::poll(&pfd, 1, wait) <= 0) return changed;
    ssize_t n = ::read(fd_, buffer, sizeof buffer);
    if (n <= 0) return changed;
    for (char* at = buffer; at < buffer + n;) {
      auto* event = reinterpret_cast<inotify_event*>(at);
      at += sizeof(inotify_event) + event->len;
      if (event->len == 0) continue;
      auto folder = folders_.find(event->wd);
      if (folder != folders_.end() && files_.count(folder->second + "/" + event->name)) changed = true;
    }
    // Gather what follows at once (the rest of one save), then report.
    if (changed) wait = 30;
  }
}

}  // namespace sp
