#include "serve/served_path.h"

#include <stdlib.h>
#include <sys/stat.h>

#include <filesystem>

namespace sp {

namespace {

std::optional<std::string> realPath(const std::string& path) {
  char* resolved = ::realpath(path.c_str(), nullptr);
  if (!resolved) return std::nullopt;
  std::string result(resolved);
  std::free(resolved);
  return result;
}

}  // namespace

std::optional<std::string> servedPath(const std::string& root, const std::string& relative) {
  if (relative.empty() || relative.front() == '/' || relative.find('\0') != std::string::npos) return std::nullopt;
  for (auto& part : std::filesystem::path(relative))
    if (part == "..") return std::nullopt;
  auto realRoot = realPath(root);
  auto real = realPath(root + "/" + relative);
  if (!realRoot || !real) return std::nullopt;
  if (real->compare(0, realRoot->size() + 1, *realRoot + "/") != 0) return std::nullopt;  // a symlink out
  struct stat st {};
  if (::stat(real->c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;
  return real;
}

}  // namespace sp
