#pragma once
// owl:imports, resolved offline as Protégé and ROS users lay out their ontologies, in this order:
//   1. an OASIS XML catalog (catalog-v001.xml, as Protégé writes it) beside the importing file;
//   2. a file in the importing file's folder whose owl:Ontology IRI or version IRI is the import IRI,
//      or whose file name is the IRI's last path segment (with or without an RDF extension);
//   3. the same two rules in every --import-path folder, then $OGSGG_IMPORT_PATH (':'-separated);
//   4. package://NAME/... through $ROS_PACKAGE_PATH; file:// IRIs as local paths.
// Nothing is ever fetched from the network.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ogsgg {

struct ImportSearchOptions {
  std::vector<std::string> importPaths;
  bool useEnvironment = true;  // read OGSGG_IMPORT_PATH and ROS_PACKAGE_PATH
};

struct ImportResolution {
  std::string path;                   // the file, or "" when not found
  std::string how;                    // "catalog <file>", "same folder (ontology IRI)", ...
  std::vector<std::string> searched;  // every place looked at, for the message when not found
};

class ImportResolver {
 public:
  explicit ImportResolver(ImportSearchOptions options);

  /** Finds the file for `iri`, imported by a file in folder `fromDir`. */
  ImportResolution resolve(const std::string& iri, const std::string& fromDir);

  /** Ontology IRIs (and version IRIs) declared by a file; cached. */
  const std::vector<std::string>& ontologyIrisOf(const std::string& path);

 private:
  std::optional<std::string> fromCatalog(const std::string& iri, const std::string& dir, std::string& note);
  std::optional<std::string> inFolder(const std::string& iri, const std::string& dir, std::string& how);
  std::optional<std::string> fromRosPackage(const std::string& iri, std::string& note);

  ImportSearchOptions m_options;
  std::map<std::string, std::map<std::string, std::string>> m_catalogs;  // catalog path -> (IRI -> file)
  std::map<std::string, std::vector<std::string>> m_ontologyIris;        // file -> its ontology IRIs
};

/** Why an import target must not be loaded (not a regular file, or neither named nor shaped like an
 *  ontology: such a file is never parsed, so no line of it can reach a message); empty if it may. */
std::string notAnOntologyFile(const std::string& path);

}  // namespace ogsgg
