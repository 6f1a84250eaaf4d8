#pragma once
// Whole JSON documents read with nlohmann::json, with our own sentence on any failure: where the
// syntax breaks (line and column), a number out of range (1e400), or data after the document.
// No library exception text reaches a user, and nothing of the file is echoed back.

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/util/result.h"

namespace ogsgg {

Result<nlohmann::json> parseJsonDocument(std::string_view text, const std::string& name);
/** What a nlohmann::json access error (a missing key, a wrong type) says, without its library prefix:
 *  "key 'hidden' not found", "type must be number, but is string". For the end of our own sentence. */
std::string jsonAccessError(const std::exception& e);

}  // namespace ogsgg
