// Status and Expected<T>: how ergc reports failures across module edges.
//
// Parsers and the container decoder never throw or assert on bad bytes; they
// return a Status whose code maps one-to-one onto the CLI's exit codes and
// whose message already names the file and the place (Draco's Status/StatusOr).
#pragma once

#include <cassert>
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace ergc {

//! What went wrong, as the CLI reports it: the values are the exit codes.
enum class StatusCode : int {
  kOk = 0,
  kInternal = 1,  //!< a bug or an unexpected library failure
  kUsage = 2,     //!< bad command-line arguments
  kBadInput = 3,  //!< unreadable, truncated or corrupt input
  kTopology = 4,  //!< input is not a closed orientable manifold, or topology not preserved
};

class Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}

  static Status ok() { return {}; }

  bool is_ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }

  //! The same status with `prefix + ": "` in front of the message.
  Status with_context(const std::string& prefix) const { return {code_, prefix + ": " + message_}; }

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

inline Status bad_input(std::string message) { return {StatusCode::kBadInput, std::move(message)}; }
inline Status topology_error(std::string message) {
  return {StatusCode::kTopology, std::move(message)};
}
inline Status internal_error(std::string message) {
  return {StatusCode::kInternal, std::move(message)};
}
inline Status usage_error(std::string message) { return {StatusCode::kUsage, std::move(message)}; }

//! A value or the Status that explains why there is none.
template <typename T>
class Expected {
 public:
  Expected(T value) : state_(std::move(value)) {}        // NOLINT: implicit by design
  Expected(Status status) : state_(std::move(status)) {  // NOLINT: implicit by design
    assert(!std::get<Status>(state_).is_ok() && "an Expected needs a value or an error");
  }

  bool has_value() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return has_value(); }

  T& value() & { return std::get<T>(state_); }
  const T& value() const& { return std::get<T>(state_); }
  T&& value() && { return std::get<T>(std::move(state_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  //! The error; only valid when there is no value.
  const Status& status() const { return std::get<Status>(state_); }

 private:
  std::variant<T, Status> state_;
};

}  // namespace ergc

//! Returns the status from the enclosing function when it is not ok.
#define ERGC_RETURN_IF_ERROR(expr)                  \
  do {                                              \
    ::ergc::Status ergc_status_ = (expr);           \
    if (!ergc_status_.is_ok()) return ergc_status_; \
  } while (false)
