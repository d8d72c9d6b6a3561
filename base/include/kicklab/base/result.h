#pragma once
// Expected failures as values: the one Result type of every KickLab library (core, db and
// video name it in their own namespaces; core::Result is base::Result). A Result<T> holds
// either a T or a one-line error message that names the file, the place and the cause.

#include <string>
#include <utility>
#include <variant>

namespace kicklab::base {

struct Error {
  std::string message;
};

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}      // NOLINT: implicit by design
  Result(Error error) : v_(std::move(error)) {}  // NOLINT: implicit by design

  bool ok() const { return std::holds_alternative<T>(v_); }
  explicit operator bool() const { return ok(); }
  /// Precondition: ok().
  T& value() & { return std::get<T>(v_); }
  const T& value() const& { return std::get<T>(v_); }
  T&& value() && { return std::get<T>(std::move(v_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  /// Precondition: !ok().
  const std::string& error() const { return std::get<Error>(v_).message; }

 private:
  std::variant<T, Error> v_;
};

/// Result of an operation without a value.
struct Ok {};
using Status = Result<Ok>;

}  // namespace kicklab::base
