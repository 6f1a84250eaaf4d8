#include "core/util/json_document.h"

#include "core/util/text.h"

#include <algorithm>

namespace ogsgg {
namespace {

// "syntax error while parsing value - invalid literal; last read: '...'" -> "invalid literal"
std::string reasonOf(const std::string& what) {
  std::string why = what;
  if (auto pos = why.find(" - "); pos != std::string::npos) why = why.substr(pos + 3);
  else if (auto pos2 = why.find("syntax error"); pos2 != std::string::npos) why = why.substr(pos2);
  if (auto pos = why.find(";"); pos != std::string::npos) why = why.substr(0, pos);
  std::replace_if(why.begin(), why.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20; }, ' ');
  return why;
}

}  // namespace

std::string jsonAccessError(const std::exception& e) {
  std::string why = e.what();
  if (why.starts_with("[json.exception.")) {
    const size_t close = why.find("] ");
    if (close != std::string::npos) why = why.substr(close + 2);
  }
  std::replace_if(why.begin(), why.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20; }, ' ');
  if (why.size() > 160) why = why.substr(0, 160) + "…";
  return why;
}

Result<nlohmann::json> parseJsonDocument(std::string_view text, const std::string& name) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const size_t at = e.byte > 0 ? e.byte - 1 : 0;
    if (at >= text.size()) return makeFileError(name, "is not valid JSON: it ends before the document does (truncated?)", lineOfOffset(text, at));
    const std::string why = reasonOf(e.what());
    if (std::string(e.what()).find("expected end of input") != std::string::npos)
      return makeFileError(name, "has data after the end of its JSON document", lineOfOffset(text, at));
    return makeFileError(name, "is not valid JSON (" + why + ")", lineOfOffset(text, at));
  } catch (const nlohmann::json::out_of_range&) {
    return makeFileError(name, "holds a number too large for a double (such as 1e400)");
  } catch (const nlohmann::json::exception&) {
    return makeFileError(name, "is not a JSON document that can be read");
  }
}

}  // namespace ogsgg
