// Errors across lib/'s interface are values, not exceptions: every fallible call returns
// Result<T>.  An Error says what kind of failure it is (the CLI maps usage errors to exit
// status 2 and everything else to 1) and names what it concerns: a file or an option.
#pragma once

#include <exception>
#include <new>
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace vitrail {

enum class ErrorKind {
  usage,  // bad option, bad parameter value, bad combination: the user must change the call
  input,  // an input file is missing, unreadable or malformed
  output, // an output cannot be written
  runtime // anything else (a back end failed, out of memory, ...)
};

struct Error {
  ErrorKind kind = ErrorKind::runtime;
  std::string subject; // the file ('path') or the option ('--ior') the error is about
  std::string message; // one line, no trailing period

  // "subject: message", on one line (newlines from libraries are folded).
  std::string what() const;

  static Error usage(std::string subject, std::string message) {
    return {ErrorKind::usage, std::move(subject), std::move(message)};
  }
  static Error input(std::string path, std::string message) {
    return {ErrorKind::input, std::move(path), std::move(message)};
  }
  static Error output(std::string path, std::string message) {
    return {ErrorKind::output, std::move(path), std::move(message)};
  }
  static Error runtime(std::string subject, std::string message) {
    return {ErrorKind::runtime, std::move(subject), std::move(message)};
  }
};

// Folds a library message (which may span lines) into one line.
std::string one_line(std::string text);

template <class T> class [[nodiscard]] Result {
public:
  Result(T value) : v_(std::move(value)) {}
  Result(Error error) : v_(std::move(error)) {}

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  T& value() & { return std::get<0>(v_); }
  const T& value() const& { return std::get<0>(v_); }
  T&& value() && { return std::get<0>(std::move(v_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  const Error& error() const { return std::get<1>(v_); }

private:
  std::variant<T, Error> v_;
};

template <> class [[nodiscard]] Result<void> {
public:
  Result() = default;
  Result(Error error) : e_(std::move(error)) {}
  bool ok() const { return !e_.has_value(); }
  explicit operator bool() const { return ok(); }
  const Error& error() const { return *e_; }

private:
  std::optional<Error> e_;
};

using Status = Result<void>;

} // namespace vitrail

namespace vitrail {

// Runs f, which returns Result<T> or Status, and turns what third-party libraries throw
// (OpenCV's cv::Exception, std::bad_alloc from a huge image) into an Error about `subject`:
// the boundary that keeps exceptions from crossing lib's interface.
template <class F> auto without_exceptions(const std::string& subject, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const std::bad_alloc&) {
    return Error::runtime(subject, "out of memory");
  } catch (const std::exception& e) {
    return Error::runtime(subject, one_line(e.what()));
  }
}

} // namespace vitrail

// Propagates an error from an expression returning Result<...>.
#define VT_TRY(expr)                                                                               \
  do {                                                                                             \
    auto&& vt_try_r_ = (expr);                                                                     \
    if (!vt_try_r_.ok()) return vt_try_r_.error();                                                 \
  } while (0)
