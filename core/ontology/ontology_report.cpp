#include "core/ontology/ontology_report.h"

#include <filesystem>
#include <functional>
#include <set>
#include <sstream>

#include "core/util/text.h"

namespace ogsgg {

std::string characteristicsText(const ObjectProperty& property) {
  std::vector<std::string> parts;
  for (Characteristic c : kAllCharacteristics)
    if (property.has(c)) parts.push_back(characteristicName(c));
  return parts.empty() ? "-" : join(parts, ", ");
}

std::string ontologyInfoText(const Ontology& onto) {
  std::ostringstream out;
  out << "Ontology " << (onto.iri().empty() ? "(no owl:Ontology IRI)" : onto.iri()) << "\n";
  auto fromFile = [&](int file) {
    return file > 0 && file < static_cast<int>(onto.files().size()) ? "  [from " + std::filesystem::path(onto.files()[static_cast<size_t>(file)]).filename().string() + "]" : std::string();
  };
  if (onto.imports().size() > 1) {
    out << "\nImports:\n";
    std::function<void(int, int)> printImport = [&](int r, int depth) {
      const ImportRecord& rec = onto.imports()[static_cast<size_t>(r)];
      out << std::string(static_cast<size_t>(2 + 2 * depth), ' ') << (rec.iri.empty() ? "(no ontology IRI)" : "<" + rec.iri + ">") << "  "
          << importStatusName(rec.status);
      if (!rec.path.empty()) out << ": " << rec.path;
      if (!rec.how.empty() && rec.status == ImportRecord::Status::Loaded) out << " (" << rec.how << ")";
      out << "\n";
      for (size_t c = 0; c < onto.imports().size(); ++c)
        if (onto.imports()[c].parent == r) printImport(static_cast<int>(c), depth + 1);
    };
    printImport(0, 0);
  } else {
    for (const std::string& f : onto.files()) out << "  file " << f << "\n";
  }
  const std::vector<int> declared = onto.declaredClasses();
  out << "\nClasses (" << declared.size();
  if (onto.ownClasses().size() != declared.size()) out << ", " << onto.ownClasses().size() << " in the main file";
  out << "):\n";
  // Tree by direct parents; a class with several parents appears under each. The children of each class, in the
  // declared order, found once (a pass over every class per class took 8 s for 60,000 classes).
  std::vector<std::vector<int>> children(static_cast<size_t>(onto.classCount()));
  for (int d : declared)
    for (int p : onto.cls(d).parents) {
      auto& list = children[static_cast<size_t>(p)];
      if (std::find(list.begin(), list.end(), d) == list.end()) list.push_back(d);
    }
  std::function<void(int, int, std::set<int>&)> print = [&](int c, int depth, std::set<int>& path) {
    out << std::string(static_cast<size_t>(2 + 2 * depth), ' ') << onto.cls(c).label << fromFile(onto.cls(c).file);
    if (!onto.cls(c).equivalents.empty()) {
      std::vector<std::string> eq;
      for (int e : onto.cls(c).equivalents) eq.push_back(onto.cls(e).label);
      out << "  (equivalent to " << join(eq, ", ") << ")";
    }
    out << "\n";
    if (!path.insert(c).second) return;
    for (int d : children[static_cast<size_t>(c)])
      if (!path.count(d)) print(d, depth + 1, path);
    path.erase(c);
  };
  for (int c : declared) {
    bool root = true;
    for (int p : onto.cls(c).parents) root = root && !onto.cls(p).declared;
    if (root) {
      std::set<int> path;
      print(c, 0, path);
    }
  }
  // Each class's restrictions, own and inherited, with where they are stated.
  std::vector<std::string> restricted;
  for (int c : declared) {
    const auto rs = onto.restrictionsOf(c);
    if (rs.empty()) continue;
    std::string line = "  " + onto.cls(c).label + ":";
    for (const auto& [from, r] : rs) {
      line += "\n    " + onto.describe(*r) + "  — " + restrictionUseName(*r);
      if (from != c) line += "  (from " + onto.cls(from).label + ")";
      if (!r->file.empty()) line += "  [" + std::filesystem::path(r->file).filename().string() + (r->line > 0 ? ":" + std::to_string(r->line) : "") + "]";
    }
    restricted.push_back(line);
  }
  if (!restricted.empty()) {
    out << "\nClass restrictions (" << restricted.size()
        << " classes, own and inherited; with --semantics restrictions, \"prunes\" clears cells of C, \"at most one\" is functional "
           "for the class's members, \"expected\" never prunes):\n";
    for (const std::string& l : restricted) out << l << "\n";
  }
  std::vector<std::string> chains;
  for (int p = 0; p < onto.propertyCount(); ++p)
    for (size_t k = 0; k < onto.property(p).chains.size(); ++k) chains.push_back("  " + onto.describeChain(p, k));
  if (!chains.empty()) {
    out << "\nProperty chains (" << chains.size() << ", in the closure with --semantics restrictions):\n";
    for (const std::string& l : chains) out << l << "\n";
  }
  std::set<std::pair<int, int>> disjoint;
  for (int c : declared)
    for (int d : onto.cls(c).disjoints) disjoint.insert({std::min(c, d), std::max(c, d)});
  out << "\nDisjoint pairs: " << disjoint.size() << "\n";

  out << "\nPredicates (" << onto.propertyCount() << "):\n";
  for (const ObjectProperty& p : onto.properties()) {
    out << "  " << p.label << fromFile(p.file) << "\n";
    out << "    characteristics: " << characteristicsText(p) << "\n";
    if (!p.inverses.empty()) {
      std::vector<std::string> inv;
      for (int q : p.inverses) inv.push_back(onto.property(q).label);
      out << "    inverse of: " << join(inv, ", ") << "\n";
    }
    if (!p.superProperties.empty()) {
      std::vector<std::string> sup;
      for (int q : p.superProperties) sup.push_back(onto.property(q).label);
      out << "    subproperty of: " << join(sup, ", ") << "\n";
    }
    out << "    domain: " << onto.describe(p.domains) << "\n";
    out << "    range: " << onto.describe(p.ranges) << "\n";
  }
  size_t unsupported = 0, warnings = 0;
  for (const OntologyNote& n : onto.report()) (n.kind == OntologyNote::Kind::Unsupported ? unsupported : warnings)++;
  out << "\nUnsupported constructs (" << unsupported << ", treated as no restriction) and warnings (" << warnings << "):\n";
  for (const OntologyNote& n : onto.report()) out << "  " << n.text() << "\n";
  return out.str();
}

}  // namespace ogsgg
