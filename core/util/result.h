#pragma once
// Result<T>: the value of a parse or I/O call, or the Error that says why there is none.
// C++20 has no std::expected; this is the small subset the project needs.

#include <cassert>
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace ogsgg {

/** What went wrong, and where: a file, a line (0 = unknown) or a field, and a sentence. */
struct Error {
  std::string file;
  int line = 0;
  std::string field;
  std::string message;
  bool cancelled = false;  // the user stopped the work (a progress callback said stop): not a failure to report

  /** "file:line: message" / "file (field): message" / "message". */
  std::string what() const;
};

Error makeError(std::string message);
Error makeFileError(std::string file, std::string message, int line = 0);
/** "<work> cancelled", with Error::cancelled set. */
Error cancelledError(const std::string& work);

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : m_data(std::in_place_index<0>, std::move(value)) {}
  Result(Error error) : m_data(std::in_place_index<1>, std::move(error)) {}

  bool ok() const { return m_data.index() == 0; }
  explicit operator bool() const { return ok(); }

  // Precondition: ok(). Calling these on an error is a programming error.
  T& value() & { assert(ok()); return std::get<0>(m_data); }
  const T& value() const& { assert(ok()); return std::get<0>(m_data); }
  T&& value() && { assert(ok()); return std::get<0>(std::move(m_data)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  // Precondition: !ok().
  const Error& error() const { assert(!ok()); return std::get<1>(m_data); }

 private:
  std::variant<T, Error> m_data;
};

/** Result of a call that returns nothing on success. */
struct Unit {};
using Status = Result<Unit>;
inline Status okStatus() { return Unit{}; }

}  // namespace ogsgg
