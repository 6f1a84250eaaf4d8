#pragma once
// What the JSON dataset formats share: reading a file whole (plain or .xz) padded for simdjson, errors that name
// the file and the field, where a syntax error is (line and column), numbers and strings written as JSON, and a
// look at the start of a file to tell the JSON formats apart by content.

#include <map>
#include <string>
#include <string_view>

#include <simdjson.h>

#include "core/util/result.h"

namespace ogsgg {

/** The file's bytes (decompressed when it is .xz), with simdjson's padding reserved behind them. */
Result<std::string> readJsonText(const std::string& path);
/** An error naming the file and the field ("annotations[3].bbox"). */
Error fieldError(const std::string& file, const std::string& field, const std::string& message);
/** Where `text` stops being JSON ("file:12:5: ..."), or "is not valid JSON". */
Error jsonSyntaxError(const std::string& text, const std::string& file);

/** Parses `text` (read by readJsonText, so padded) into `root` with `parser`; a syntax error says where. */
Status parseJsonDom(simdjson::dom::parser& parser, const std::string& text, const std::string& name, simdjson::dom::element& root);
/** An integer, also when written as a whole float ("3.0"); false for anything else or out of int64's range. */
bool jsonInteger(simdjson::dom::element e, int64_t& out);
/** An image's og-sgg tags from an extra "tags" object (string values; others are skipped). */
void readJsonTags(simdjson::dom::element image, std::map<std::string, std::string>& tags);
/** `, "tags": {...}` when there are tags. */
void appendJsonTags(std::string& out, const std::map<std::string, std::string>& tags);

/** A writer's output collected in memory (the `*Text()` forms of the streamed writers). */
struct JsonTextSink {
  std::string& text;
  void write(std::string_view bytes) { text.append(bytes); }
};

/** JSON has no NaN or infinity: such a value is written as null. */
void appendNumber(std::string& out, double v);
void appendInt(std::string& out, long long v);
void appendJsonString(std::string& out, std::string_view s);

/** The first bytes of a plain (not compressed) file, up to `bytes`; "" when it cannot be read. */
std::string jsonHead(const std::string& path, size_t bytes = 1 << 16);
/** The first character that is not white space ('{', '[', ...; 0 when none). */
char firstJsonChar(std::string_view head);
/** Whether `head` holds the key "key" (with its quotes, followed by a colon). */
bool hasJsonKey(std::string_view head, std::string_view key);

}  // namespace ogsgg
