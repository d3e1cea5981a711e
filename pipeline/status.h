// Status: the error value every library function returns; only main prints it.
#pragma once

#include <optional>
#include <string>
#include <utility>

namespace sp {

// What kind of failure a Status carries; main maps it to an exit code.
enum class StatusCode {
  kOk = 0,
  kBadInput,     // the user's scene or puppet is wrong (exit 1)
  kUsage,        // the command line is wrong (exit 2)
  kIoError,      // a file could not be read or written (exit 1)
  kFailed,       // a stage could not do its work, e.g. planning failed (exit 1)
  kInterrupted,  // the build was stopped by a signal (exit 130)
  kInternal,     // a bug (exit 1, "internal error")
};

// A result with an optional message. Cheap to copy when ok.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}

  static Status ok() { return {}; }
  static Status badInput(std::string m) { return {StatusCode::kBadInput, std::move(m)}; }
  static Status usage(std::string m) { return {StatusCode::kUsage, std::move(m)}; }
  static Status ioError(std::string m) { return {StatusCode::kIoError, std::move(m)}; }
  static Status failed(std::string m) { return {StatusCode::kFailed, std::move(m)}; }
  static Status interrupted(std::string m) { return {StatusCode::kInterrupted, std::move(m)}; }
  static Status internal(std::string m) { return {StatusCode::kInternal, std::move(m)}; }

  bool isOk() const { return code_ == StatusCode::kOk; }
  explicit operator bool() const { return isOk(); }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

// A value or the Status that explains why there is none.
template <typename T>
class [[nodiscard]] StatusOr {
 public:
  StatusOr(T value) : value_(std::move(value)) {}  // NOLINT: implicit by design
  StatusOr(Status status) : status_(std::move(status)) {}  // NOLINT: implicit by design

  bool isOk() const { return status_.isOk() && value_.has_value(); }
  const Status& status() const { return status_; }
  T& value() { return *value_; }
  const T& value() const { return *value_; }
  T& operator*() { return *value_; }
  const T& operator*() const { return *value_; }
  T* operator->() { return &*value_; }
  const T* operator->() const { return &*value_; }

 private:
  Status status_;
  std::optional<T> value_;
};

// Propagates a failing Status to the caller.
#define SP_RETURN_IF_ERROR(expr)          \
  do {                                    \
    ::sp::Status sp_status_ = (expr);     \
    if (!sp_status_.isOk()) return sp_status_; \
  } while (0)

}  // namespace sp
