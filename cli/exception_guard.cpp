#include "cli/exception_guard.h"

#include <exception>
#include <new>

namespace sp {

int exitCodeCatchingExceptions(const std::function<int()>& body, std::FILE* err) {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    std::fprintf(err, "shadowplay: internal error: out of memory (std::bad_alloc); please report this with the input\n");
  } catch (const std::exception& e) {
    std::fprintf(err, "shadowplay: internal error: uncaught exception: %s; please report this with the input\n",
                 e.what());
  } catch (...) {
    std::fprintf(err, "shadowplay: internal error: uncaught exception of unknown type; please report this with the input\n");
  }
  return 1;
}

}  // namespace sp
