// owl:imports resolved offline: catalog, same folder (by ontology IRI and by file name), import
// paths, ROS packages; cycles and duplicates once; unresolved imports reported with where we looked.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <tuple>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/ontology/constraint_tensor.h"
#include "core/ontology/ontology.h"
#include "core/util/text.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kTop = test::repoPath("tests/data/ontology/modular/top.ttl");

OntologyLoadOptions isolated() {
  OntologyLoadOptions o;
  o.useEnvironment = false;  // the user's OGSGG_IMPORT_PATH / ROS_PACKAGE_PATH must not change results
  return o;
}

std::set<std::tuple<std::string, std::string, std::string>> cells(const Ontology& o, const ConstraintTensor& c) {
  std::set<std::tuple<std::string, std::string, std::string>> out;
  for (int s = 0; s < c.classCount(); ++s)
    for (int t = 0; t < c.classCount(); ++t)
      for (int p = 0; p < c.predicateCount(); ++p)
        if (c.allowed(s, t, p)) out.emplace(o.cls(c.ontologyClass(s)).label, o.property(p).label, o.cls(c.ontologyClass(t)).label);
  return out;
}

const ImportRecord* findImport(const Ontology& o, const std::string& iri) {
  for (const ImportRecord& r : o.imports())
    if (r.iri == iri) return &r;
  return nullptr;
}

TEST(Imports, TensorEqualsTheSameAxiomsInOneFile) {
  auto modular = Ontology::load(kTop, isolated());
  ASSERT_TRUE(modular) << modular.error().what();
  auto single = Ontology::load(test::repoPath("tests/data/ontology/modular-combined.ttl"), isolated());
  ASSERT_TRUE(single) << single.error().what();
  EXPECT_EQ(modular->files().size(), 4u);  // top, middle, extra, core: the cycle and the duplicate load once
  EXPECT_EQ(modular->declaredClasses().size(), single->declaredClasses().size());
  EXPECT_EQ(modular->propertyCount(), single->propertyCount());
  const auto a = cells(*modular, ConstraintTensor::build(*modular, modular->declaredClasses()));
  const auto b = cells(*single, ConstraintTensor::build(*single, single->declaredClasses()));
  EXPECT_EQ(a, b);
  EXPECT_TRUE(a.count({"robot", "on top of", "desk"}));
  EXPECT_TRUE(a.count({"person", "drinks from", "mug"}));
  EXPECT_TRUE(a.count({"desk", "below", "mug"}));  // inverse declared in the middle layer
}

TEST(Imports, HowEachImportWasResolved) {
  auto o = Ontology::load(kTop, isolated());
  ASSERT_TRUE(o);
  ASSERT_EQ(o->imports().size(), 7u);
  EXPECT_EQ(o->imports()[0].status, ImportRecord::Status::Main);
  EXPECT_EQ(o->imports()[0].iri, "http://example.org/modular/top");
  const ImportRecord* middle = findImport(*o, "http://example.org/modular/middle");
  ASSERT_NE(middle, nullptr);
  EXPECT_EQ(middle->status, ImportRecord::Status::Loaded);
  EXPECT_THAT(middle->how, HasSubstr("catalog"));
  EXPECT_THAT(middle->path, HasSubstr("parts/middle.owl"));
  const ImportRecord* core = findImport(*o, "http://example.org/modular/core-ontology");
  ASSERT_NE(core, nullptr);
  EXPECT_THAT(core->how, HasSubstr("ontology IRI"));
  EXPECT_EQ(core->parent, static_cast<int>(middle - o->imports().data()));
  const ImportRecord* extra = findImport(*o, "http://example.org/modular/extra");
  ASSERT_NE(extra, nullptr);
  EXPECT_THAT(extra->how, HasSubstr("same-name file"));
  int again = 0;
  for (const ImportRecord& r : o->imports()) again += r.status == ImportRecord::Status::AlreadyLoaded;
  EXPECT_EQ(again, 2);  // extra -> top (cycle), extra -> middle (duplicate)
}

TEST(Imports, UnresolvedImportIsAWarningNamingWhereWeLooked) {
  auto o = Ontology::load(kTop, isolated());
  ASSERT_TRUE(o);
  const ImportRecord* missing = findImport(*o, "http://example.org/nowhere/missing.owl");
  ASSERT_NE(missing, nullptr);
  EXPECT_EQ(missing->status, ImportRecord::Status::Unresolved);
  ASSERT_FALSE(o->report().empty());
  const OntologyNote& n = o->report().front();
  EXPECT_EQ(n.kind, OntologyNote::Kind::Warning);
  EXPECT_THAT(n.message, HasSubstr("owl:imports <http://example.org/nowhere/missing.owl> could not be resolved offline"));
  EXPECT_THAT(n.message, HasSubstr("catalog-v001.xml (no entry)"));
  EXPECT_THAT(n.message, HasSubstr("modular (no file with that ontology IRI or name)"));
  EXPECT_EQ(n.file, kTop);
  EXPECT_GE(n.line, 8);  // Raptor places Turtle statements at a line of the statement block (8-11 here)
  EXPECT_LE(n.line, 11);
}

TEST(Imports, StrictImportsMakeItAnError) {
  OntologyLoadOptions o = isolated();
  o.strictImports = true;
  auto r = Ontology::load(kTop, o);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().file, kTop);
  EXPECT_THAT(r.error().message, HasSubstr("missing.owl> could not be resolved offline"));
  EXPECT_THAT(r.error().message, HasSubstr("--strict-imports"));
}

TEST(Imports, NoneLoadsTheFileAlone) {
  OntologyLoadOptions o = isolated();
  o.imports = ImportMode::None;
  auto alone = Ontology::load(kTop, o);
  ASSERT_TRUE(alone) << alone.error().what();
  EXPECT_EQ(alone->files().size(), 1u);
  EXPECT_EQ(alone->propertyCount(), 1);
  int notFollowed = 0;
  for (const ImportRecord& r : alone->imports()) notFollowed += r.status == ImportRecord::Status::NotFollowed;
  EXPECT_EQ(notFollowed, 3);
  // Same tensor as parsing the file by itself.
  auto graph = RdfGraph::parseFile(kTop);
  ASSERT_TRUE(graph);
  auto direct = Ontology::fromGraph(*graph);
  ASSERT_TRUE(direct);
  EXPECT_EQ(cells(*alone, ConstraintTensor::build(*alone, alone->ownClasses())),
            cells(*direct, ConstraintTensor::build(*direct, direct->ownClasses())));
  // And not the tensor with imports: the main file's classes gain the imported predicates.
  auto full = Ontology::load(kTop, isolated());
  ASSERT_TRUE(full);
  const auto withImports = cells(*full, ConstraintTensor::build(*full, full->ownClasses()));
  EXPECT_TRUE(withImports.count({"mug", "on top of", "desk"}));
  EXPECT_FALSE(cells(*alone, ConstraintTensor::build(*alone, alone->ownClasses())).count({"mug", "on top of", "desk"}));
}

TEST(Imports, EntitiesRememberTheirFileAndOwnClassesAreTheMainFiles) {
  auto o = Ontology::load(kTop, isolated());
  ASSERT_TRUE(o);
  std::set<std::string> own;
  for (int c : o->ownClasses()) own.insert(o->cls(c).label);
  EXPECT_EQ(own, (std::set<std::string>{"mug", "stool", "desk"}));
  const OntologyClass& chair = o->cls(o->matchClass("chair").index);
  EXPECT_EQ(chair.iri, "http://example.org/modular#Chair");
  EXPECT_THAT(o->files()[static_cast<size_t>(chair.file)], HasSubstr("core.ttl"));
  const ObjectProperty& holds = o->property(o->matchProperty("holds").index);
  EXPECT_THAT(o->files()[static_cast<size_t>(holds.file)], HasSubstr("middle.owl"));
  auto all = ConstraintTensor::build(*o, ClassSelection::all());
  auto loaded = ConstraintTensor::build(*o, ClassSelection::allLoaded());
  ASSERT_TRUE(all && loaded);
  EXPECT_EQ(all->classCount(), 3);
  EXPECT_EQ(loaded->classCount(), 14);
}

class ImportPaths : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test::scratchDir("import-paths");
    fs::create_directories(dir + "/lib");
    fs::create_directories(dir + "/app");
    fs::copy_file(test::repoPath("tests/data/ontology/modular/parts/core.ttl"), dir + "/lib/core.ttl");
    std::ofstream(dir + "/app/main.ttl") << "@prefix owl: <http://www.w3.org/2002/07/owl#> .\n"
                                            "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n"
                                            "<http://example.org/app> a owl:Ontology ; owl:imports <http://example.org/modular/core-ontology> .\n"
                                            "<http://example.org/app#Kettle> a owl:Class ; rdfs:subClassOf <http://example.org/modular#Tool> .\n";
  }
  std::string dir;
};

TEST_F(ImportPaths, FolderGivenAsImportPath) {
  OntologyLoadOptions o = isolated();
  auto without = Ontology::load(dir + "/app/main.ttl", o);
  ASSERT_TRUE(without);
  EXPECT_EQ(without->files().size(), 1u);
  EXPECT_THAT(without->report().front().message, HasSubstr("no --import-path or OGSGG_IMPORT_PATH folders"));
  o.importPaths = {dir + "/nowhere", dir + "/lib"};
  auto with = Ontology::load(dir + "/app/main.ttl", o);
  ASSERT_TRUE(with) << with.error().what();
  EXPECT_EQ(with->files().size(), 2u);
  EXPECT_TRUE(with->isSubClassOf(with->matchClass("Kettle").index, with->matchClass("object").index));
  EXPECT_THAT(with->imports()[1].how, HasSubstr("import path"));
}

TEST_F(ImportPaths, EnvironmentImportPath) {
  ::setenv("OGSGG_IMPORT_PATH", (dir + "/nowhere:" + dir + "/lib").c_str(), 1);
  OntologyLoadOptions o;
  auto with = Ontology::load(dir + "/app/main.ttl", o);
  ::unsetenv("OGSGG_IMPORT_PATH");
  ASSERT_TRUE(with);
  EXPECT_EQ(with->files().size(), 2u);
}

TEST_F(ImportPaths, RosPackageUris) {
  fs::create_directories(dir + "/ros/src/kitchen_onto/owl");
  std::ofstream(dir + "/ros/src/kitchen_onto/package.xml") << "<package><name>kitchen_onto</name></package>\n";
  fs::copy_file(dir + "/lib/core.ttl", dir + "/ros/src/kitchen_onto/owl/core.ttl");
  std::ofstream(dir + "/app/ros.ttl") << "@prefix owl: <http://www.w3.org/2002/07/owl#> .\n"
                                         "<http://example.org/ros> a owl:Ontology ; owl:imports <package://kitchen_onto/owl/core.ttl> .\n"
                                         "<http://example.org/ros#Kettle> a owl:Class .\n";
  ::setenv("ROS_PACKAGE_PATH", (dir + "/ros").c_str(), 1);
  auto o = Ontology::load(dir + "/app/ros.ttl");
  ::unsetenv("ROS_PACKAGE_PATH");
  ASSERT_TRUE(o) << o.error().what();
  ASSERT_EQ(o->files().size(), 2u);
  EXPECT_EQ(o->imports()[1].how, "ROS package");
  auto unset = Ontology::load(dir + "/app/ros.ttl", isolated());
  ASSERT_TRUE(unset);
  EXPECT_THAT(unset->report().front().message, HasSubstr("ROS_PACKAGE_PATH (not set)"));
}

TEST_F(ImportPaths, BrokenImportedFileIsAnErrorNamingTheChain) {
  std::ofstream(dir + "/lib/core.ttl") << "this is not turtle\n";
  OntologyLoadOptions o = isolated();
  o.importPaths = {dir + "/lib"};
  // The same-name rule cannot match ("core-ontology" != "core"), and the IRI scan cannot parse the file.
  auto r = Ontology::load(dir + "/app/main.ttl", o);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->files().size(), 1u);
  fs::rename(dir + "/lib/core.ttl", dir + "/lib/core-ontology.ttl");
  auto broken = Ontology::load(dir + "/app/main.ttl", o);
  ASSERT_FALSE(broken);
  EXPECT_THAT(broken.error().what(), HasSubstr("core-ontology.ttl:1: not valid Turtle"));
  EXPECT_THAT(broken.error().message, HasSubstr("imported as <http://example.org/modular/core-ontology> by"));
}

}  // namespace
}  // namespace ogsgg
