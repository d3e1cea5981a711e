// Tells when any of a set of files changes on disk (inotify). Editors save by writing the file
// in place or by writing a new one and renaming it over the old, so the folders are watched and
// the events filtered by name.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

namespace sp {

// Watches files for changes; one instance per watcher thread.
class FileWatcher {
 public:
  FileWatcher();
  ~FileWatcher();
  FileWatcher(const FileWatcher&) = delete;
  FileWatcher& operator=(const FileWatcher&) = delete;

  // Whether inotify could be set up.
  bool ok() const { return fd_ >= 0; }
  // Replaces the watched set with `paths` (files; their folders are what inotify watches).
  void watch(const std::vector<std::string>& paths);
  // Waits up to `timeoutMs` for a change to a watched file; true when one came. Changes that
  // arrive together (an editor's write, rename and chmod) count as one.
  bool waitForChange(int timeoutMs);

 private:
  int fd_ = -1;
  std::map<int, std::string> folders_;  // inotify watch -> the folder it watches
  std::set<std::string> files_;  // absolute paths
};

}  // namespace sp
