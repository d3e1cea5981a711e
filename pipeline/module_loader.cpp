#include "pipeline/module_loader.h"

#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

namespace sp {

const void* loadModuleTable(const std::string& moduleName, const char* entrySymbol, const std::string& fallbackPath,
                            const std::string& purpose) {
  std::string tried;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  std::vector<std::string> candidates{(exe.parent_path() / moduleName).string()};
  if (!fallbackPath.empty()) candidates.push_back(fallbackPath);
  for (const std::string& path : candidates) {
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      tried += std::string("\n  ") + dlerror();
      continue;
    }
    auto entry = reinterpret_cast<const void* (*)()>(dlsym(handle, entrySymbol));
    if (entry != nullptr) return entry();
    tried += "\n  " + path + ": no " + entrySymbol;
  }
  std::fprintf(stderr, "error while loading shared libraries: cannot load %s, which %s:%s\n", moduleName.c_str(),
               purpose.c_str(), tried.c_str());
  std::_Exit(127);
}

}  // namespace sp
