#include "cli/exception_guard.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace sp {
namespace {

// What the guard wrote to its error stream while running `body`, and the exit code.
std::pair<int, std::string> run(const std::function<int()>& body) {
  std::FILE* err = std::tmpfile();
  int code = exitCodeCatchingExceptions(body, err);
  std::rewind(err);
  std::string text;
  for (int c; (c = std::fgetc(err)) != EOF;) text.push_back(static_cast<char>(c));
  std::fclose(err);
  return {code, text};
}

TEST(ExceptionGuard, PassesTheBodysExitCodeThroughAndWritesNothing) {
  auto [code, text] = run([] { return 130; });
  EXPECT_EQ(code, 130);
  EXPECT_EQ(text, "");
}

TEST(ExceptionGuard, ReportsOutOfMemoryAsAnInternalErrorWithExit1) {
  auto [code, text] = run([]() -> int { throw std::bad_alloc(); });
  EXPECT_EQ(code, 1);
  EXPECT_NE(text.find("shadowplay: internal error: out of memory"), std::string::npos) << text;
}

TEST(ExceptionGuard, NamesAStdExceptionsMessage) {
  auto [code, text] = run([]() -> int { throw std::runtime_error("vector::_M_range_check"); });
  EXPECT_EQ(code, 1);
  EXPECT_NE(text.find("internal error: uncaught exception: vector::_M_range_check"), std::string::npos) << text;
}

TEST(ExceptionGuard, CatchesAnExceptionOfAnyType) {
  auto [code, text] = run([]() -> int { throw 42; });
  EXPECT_EQ(code, 1);
  EXPECT_NE(text.find("of unknown type"), std::string::npos) << text;
}

}  // namespace
}  // namespace sp
