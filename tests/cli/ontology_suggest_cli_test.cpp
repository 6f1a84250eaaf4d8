// `ogsgg ontology suggest` as an ontology engineer runs it: the sample robot set with chairs "holding" cups in six
// images (teresa.owl's holding has the domain person) proposes widening that domain, written as a Turtle patch and as
// SPARQL Update; the clean sample proposes nothing; a wrong output name is named.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/scene/formats/ogsgg_json.h"
#include "core/util/text.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

TEST(OntologySuggestCli, ChairsHoldingCupsWidenTheDomainOfHolding) {
  const std::string dir = test::scratchDir("cli-ontology-suggest");
  const std::string sample = test::repoPath("sample_data/teresa-like/teresa-like.json");
  auto ds = readOgsggJson(sample, defaultNamesPath(sample));
  ASSERT_TRUE(ds);
  const int chair = *ds->classes.find("chair"), cup = *ds->classes.find("cup"), holding = *ds->predicates.find("holding");
  int added = 0;
  for (SceneGraph& g : ds->images) {
    int c = -1, u = -1;
    for (size_t k = 0; k < g.objects.size(); ++k) {
      if (g.objects[k].cls == chair && c < 0) c = static_cast<int>(k);
      if (g.objects[k].cls == cup && u < 0) u = static_cast<int>(k);
    }
    if (c < 0 || u < 0 || added >= 6) continue;
    g.addTriplet({c, holding, u});
    ++added;
  }
  ASSERT_EQ(added, 6);
  ASSERT_TRUE(writeOgsggJson(*ds, dir + "/ev.json", dir + "/ev-names.json"));
  const std::string onto = test::repoPath("ontologies/teresa.owl");
  const test::CliRun r = test::ogsgg("ontology suggest " + onto + " --dataset " + dir + "/ev.json -o " + dir + "/patch.ttl");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("widen the domain of holding from person to"));
  EXPECT_THAT(r.out, HasSubstr("6 triplets in 6 images"));
  std::string patch;
  ASSERT_TRUE(readFile(dir + "/patch.ttl", patch));
  EXPECT_THAT(patch, HasSubstr("# remove\n<https://ogsgg.dev/ontologies/teresa#holding> <http://www.w3.org/2000/01/rdf-schema#domain> "
                               "<https://ogsgg.dev/ontologies/teresa#Person> .\n"));
  const test::CliRun rq = test::ogsgg("ontology suggest " + onto + " --dataset " + dir + "/ev.json -o " + dir + "/patch.rq");
  ASSERT_EQ(rq.code, 0) << rq.out;
  std::string update;
  ASSERT_TRUE(readFile(dir + "/patch.rq", update));
  EXPECT_EQ(update.rfind("DELETE DATA {\n", 0), 0u);
  EXPECT_THAT(update, HasSubstr("INSERT DATA {\n"));
  // The sample as annotated: nothing to propose.
  const test::CliRun clean = test::ogsgg("ontology suggest " + onto + " --dataset " + sample);
  ASSERT_EQ(clean.code, 0) << clean.out;
  EXPECT_THAT(clean.out, HasSubstr("Suggested ontology changes: 0"));
  const test::CliRun bad = test::ogsgg("ontology suggest " + onto + " --dataset " + sample + " -o " + dir + "/patch.txt");
  EXPECT_NE(bad.code, 0);
  EXPECT_THAT(bad.out, HasSubstr("patch.txt"));
}

}  // namespace
}  // namespace ogsgg
