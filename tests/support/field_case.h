#pragma once
// One refused input of a reader's table-driven test: a text with `from` replaced by `to`, refused with `field` and a
// message holding `message`.

#include <ostream>
#include <string>

namespace ogsgg::test {

struct FieldCase {
  const char* name;
  const char* from;  // replaced in the test's valid text
  const char* to;
  const char* field;
  const char* message;
};
inline void PrintTo(const FieldCase& c, std::ostream* os) { *os << c.name; }

/** `text` with the first `c.from` replaced by `c.to`; "" when `c.from` is not in it. */
inline std::string withCase(std::string text, const FieldCase& c) {
  const size_t at = text.find(c.from);
  if (at == std::string::npos) return "";
  return text.replace(at, std::string(c.from).size(), c.to);
}

}  // namespace ogsgg::test
