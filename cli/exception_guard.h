// The last line of defence in main: what a stage did not turn into a Status is a bug, reported
// as an internal error with exit 1 instead of an abort.
#pragma once

#include <cstdio>
#include <functional>

namespace sp {

// Runs `body` and returns its exit code; an exception that escapes it (std::bad_alloc, any
// std::exception, anything else) is written to `err` as "shadowplay: internal error: ..." and
// gives exit code 1.
int exitCodeCatchingExceptions(const std::function<int()>& body, std::FILE* err);

}  // namespace sp
