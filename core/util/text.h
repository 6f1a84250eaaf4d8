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

/** Reads a whole file into out; false when it cannot be opened. */
bool readFile(const std::string& path, std::string& out);

}  // namespace ogsgg
