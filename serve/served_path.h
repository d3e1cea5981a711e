// Which file under the output folder a request path names, if any: the server serves only what
// it built.
#pragma once

#include <optional>
#include <string>

namespace sp {

// The real path of `relative` under `root` when it names a regular file inside `root`; nullopt
// for anything else: an absolute path, a `..` component, a symlink that leads out of `root`, a
// folder, a missing file. `root` must exist.
std::optional<std::string> servedPath(const std::string& root, const std::string& relative);

}  // namespace sp
