#include "core/scene/formats/json_support.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>
#include <simdjson.h>

#include "core/util/atomic_file.h"
#include "core/util/json_document.h"
#include "core/util/text.h"
#include "core/util/xz.h"

namespace ogsgg {

Result<std::string> readJsonText(const std::string& path) {
  std::string bytes;
  if (!std::filesystem::exists(path)) return makeFileError(path, "no such file");
  // .xz is binary; plain JSON is text, and a NUL near its start refuses it before it is read whole.
  const bool xz = hasXzMagic(readHead(path, 6));
  if (!(xz ? readFile(path, bytes) : readTextFile(path, bytes))) return makeFileError(path, readProblem(path));
  if (xz) {
    auto plain = decompressXz(bytes);
    if (!plain) return makeFileError(path, plain.error().message);
    bytes = std::move(plain).value();
  }
  bytes.reserve(bytes.size() + simdjson::SIMDJSON_PADDING);  // lets the parser read it in place
  return bytes;
}

Error fieldError(const std::string& file, const std::string& field, const std::string& message) {
  Error e = makeFileError(file, message);
  e.field = field;
  return e;
}

// simdjson says what is wrong but not where; nlohmann finds the place (only on this error path).
Error jsonSyntaxError(const std::string& text, const std::string& file) {
  auto parsed = parseJsonDocument(text, file);
  return parsed ? makeFileError(file, "is not valid JSON") : parsed.error();
}

Status parseJsonDom(simdjson::dom::parser& parser, const std::string& text, const std::string& name, simdjson::dom::element& root) {
  const bool padded = text.capacity() - text.size() >= simdjson::SIMDJSON_PADDING;
  if (parser.parse(text.data(), text.size(), !padded).get(root)) return jsonSyntaxError(text, name);
  return okStatus();
}

bool jsonInteger(simdjson::dom::element e, int64_t& out) {
  if (e.get_int64().get(out) == simdjson::SUCCESS) return true;
  double d;
  // Range first: converting a double outside int64's range is undefined behaviour.
  if (e.get_double().get(d) == simdjson::SUCCESS && std::abs(d) < 9.0e18 && d == std::floor(d)) {
    out = static_cast<int64_t>(d);
    return true;
  }
  return false;
}

void readJsonTags(simdjson::dom::element image, std::map<std::string, std::string>& tags) {
  simdjson::dom::element v;
  simdjson::dom::object object;
  if (image["tags"].get(v) || v.get_object().get(object)) return;
  for (auto [k, tv] : object) {
    std::string_view text;
    if (!tv.get_string().get(text)) tags[std::string(k)] = std::string(text);
  }
}

void appendJsonTags(std::string& out, const std::map<std::string, std::string>& tags) {
  if (tags.empty()) return;
  out += ", \"tags\": {";
  bool first = true;
  for (const auto& [k, v] : tags) {
    if (!first) out += ", ";
    first = false;
    appendJsonString(out, k);
    out += ": ";
    appendJsonString(out, v);
  }
  out += "}";
}

void appendNumber(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, end);
}

void appendInt(std::string& out, long long v) {
  char buf[24];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, end);
}

void appendJsonString(std::string& out, std::string_view s) {
  out += nlohmann::json(std::string(s)).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string jsonHead(const std::string& path, size_t bytes) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return "";
  return readHead(path, bytes);
}

char firstJsonChar(std::string_view head) {
  for (char c : head)
    if (c != ' ' && c != '\t' && c != '\n' && c != '\r') return c;
  return 0;
}

bool hasJsonKey(std::string_view head, std::string_view key) {
  const std::string quoted = "\"" + std::string(key) + "\"";
  for (size_t at = head.find(quoted); at != std::string_view::npos; at = head.find(quoted, at + 1)) {
    size_t i = at + quoted.size();
    while (i < head.size() && (head[i] == ' ' || head[i] == '\t' || head[i] == '\n' || head[i] == '\r')) ++i;
    if (i < head.size() && head[i] == ':') return true;
  }
  return false;
}

}  // namespace ogsgg
