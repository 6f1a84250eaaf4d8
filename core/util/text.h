#pragma once
// Name handling shared by every module that matches dataset names to ontology labels.

#include <string>
#include <string_view>
#include <vector>

namespace ogsgg {

/**
 * The matching key of a class or predicate name (DESIGN.md "Ontology"): lower case, with
 * spaces and underscores removed, so "WalkingFrame", "walking frame" and "walking_frame"
 * share the key "walkingframe".
 */
std::string matchKey(std::string_view name);

/** "WalkingFrame" -> "walking frame", "sitting_on" -> "sitting on": for display and word lookup. */
std::string splitWords(std::string_view name);

/** Text after the last '#' or, failing that, the last '/' of an IRI. */
std::string iriFragment(std::string_view iri);

std::string trim(std::string_view s);
/** The trimmed, non-empty lines of a names file, '#' comment lines left out. */
std::vector<std::string> nameLines(std::string_view text);
std::string join(const std::vector<std::string>& parts, std::string_view separator);
/** Natural order of names: digit runs compare as numbers ("2" < "10" < "100", "img9" < "img10"), the rest
 *  byte by byte; equal numbers with more leading zeros after, so the order is total. */
bool naturalLess(std::string_view a, std::string_view b);

/** Reads a whole regular file into out; false when it is missing, unreadable, or not a regular file
 *  (a device such as /dev/zero, a FIFO, a socket, a folder: reading one could take forever). */
bool readFile(const std::string& path, std::string& out);
/** readFile for text formats: also refused when the first 64 KiB hold a NUL byte (a binary file, or a
 *  sparse one of zeros), judged before the rest is read. */
bool readTextFile(const std::string& path, std::string& out);
/** Up to n first bytes of a regular file (empty if it is not one). */
std::string readHead(const std::string& path, size_t n);
/** Why readFile(path) fails, as the end of a sentence ("no such file", "is a device or FIFO, not a
 *  regular file", ...); empty when it would not. */
std::string fileProblem(const std::string& path);
/** fileProblem(path), else a NUL byte near the start (for readTextFile), else "cannot be read": the end
 *  of a sentence after a failed readFile or readTextFile. */
std::string readProblem(const std::string& path);
/** Byte offset of the first byte that is not part of well-formed UTF-8, or npos when all of it is. */
size_t invalidUtf8At(std::string_view text);
/** 1-based line of a byte offset. */
int lineOfOffset(std::string_view text, size_t offset);
/** Text safe to put in a message: control characters and invalid UTF-8 escaped (\n, \x00), at most
 *  `limit` bytes kept ("…" marks a cut). */
std::string printable(std::string_view text, size_t limit = 200);

}  // namespace ogsgg
