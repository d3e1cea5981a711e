// Loading a module of this program: a shared object built beside the executable that holds code
// whose libraries only some runs need (image codecs, the planner, GL, sound, video), so that a
// process that never calls it never loads them.
#pragma once

#include <string>

namespace sp {

// The table that module `moduleName`'s one exported function `entrySymbol` returns. Looks beside
// the executable, then at `fallbackPath` (where the build put it; empty: nowhere else). A module
// that cannot be loaded ends the process with the dynamic loader's exit code (127) and a message
// saying what the module does (`purpose`), as a missing shared library did at start: callers
// must not mistake a broken install for a bad input.
const void* loadModuleTable(const std::string& moduleName, const char* entrySymbol, const std::string& fallbackPath,
                            const std::string& purpose);

}  // namespace sp
