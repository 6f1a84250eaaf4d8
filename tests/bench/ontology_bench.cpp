// Ontology engine benchmarks: load + tensor for teresa.owl and pizza.owl, and the tensor of a
// generated 2,000-class ontology (goals: teresa under 5 ms; 2,000 classes under 1 s, <= 1 bit per cell).

#include <filesystem>
#include <fstream>

#include <benchmark/benchmark.h>

#include "core/ontology/constraint_tensor.h"
#include "core/ontology/reasoner.h"
#include "tests/bench/generated_ontology.h"

namespace {

using namespace ogsgg;

void loadAndBuild(benchmark::State& state, const std::string& path) {
  if (!std::filesystem::exists(path)) {
    state.SkipWithError((path + " is absent").c_str());
    return;
  }
  for (auto _ : state) {
    auto onto = Ontology::load(path);
    if (!onto) {
      state.SkipWithError(onto.error().what().c_str());
      return;
    }
    ConstraintTensor c = ConstraintTensor::build(*onto, onto->declaredClasses());
    benchmark::DoNotOptimize(c.countAllowed());
    state.counters["classes"] = c.classCount();
    state.counters["predicates"] = c.predicateCount();
  }
}

void BM_TeresaLoadAndTensor(benchmark::State& state) { loadAndBuild(state, OGSGG_SOURCE_DIR "/ontologies/teresa.owl"); }
void BM_TeleportaLoadAndTensor(benchmark::State& state) { loadAndBuild(state, OGSGG_SOURCE_DIR "/../shared/reference/TeleportaOnto.owl"); }
void BM_PizzaLoadAndTensor(benchmark::State& state) { loadAndBuild(state, OGSGG_SOURCE_DIR "/../shared/reference/pizza.owl"); }

const Ontology& generated() {
  static const Ontology onto = [] {
    RdfGraph g;
    RdfParseOptions o{RdfSyntax::Turtle, "http://example.org/gen"};
    if (!g.addText(bench::generatedOntologyTurtle(2000, 6, 50, 7), "generated.ttl", o)) std::abort();
    auto loaded = Ontology::fromGraph(g);
    if (!loaded) std::abort();
    return std::move(loaded).value();
  }();
  return onto;
}

void BM_Generated2000ParseAndLoad(benchmark::State& state) {
  const std::string ttl = bench::generatedOntologyTurtle(2000, 6, 50, 7);
  for (auto _ : state) {
    RdfGraph g;
    RdfParseOptions o{RdfSyntax::Turtle, "http://example.org/gen"};
    if (!g.addText(ttl, "generated.ttl", o)) std::abort();
    auto onto = Ontology::fromGraph(g);
    benchmark::DoNotOptimize(onto.ok());
  }
  state.counters["turtle_bytes"] = static_cast<double>(ttl.size());
}

void BM_Generated2000Tensor(benchmark::State& state) {
  const Ontology& onto = generated();
  const std::vector<int> classes = onto.declaredClasses();
  uint64_t bytes = 0, cells = 0, allowed = 0;
  for (auto _ : state) {
    ConstraintTensor c = ConstraintTensor::build(onto, classes);
    bytes = c.storageBytes();
    cells = c.cellCount();
    allowed = c.countAllowed();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["classes"] = static_cast<double>(classes.size());
  state.counters["predicates"] = onto.propertyCount();
  state.counters["bytes"] = static_cast<double>(bytes);
  state.counters["bits_per_cell"] = 8.0 * static_cast<double>(bytes) / static_cast<double>(cells);
  state.counters["allowed_fraction"] = static_cast<double>(allowed) / static_cast<double>(cells);
}

void BM_Generated2000RowLookup(benchmark::State& state) {
  const Ontology& onto = generated();
  static const ConstraintTensor c = ConstraintTensor::build(onto, onto.declaredClasses());
  uint64_t acc = 0;
  int s = 0, o = 1;
  for (auto _ : state) {
    acc ^= c.row(s, o);
    s = (s + 7) % c.classCount();
    o = (o + 13) % c.classCount();
  }
  benchmark::DoNotOptimize(acc);
}

// A chain of 5 files of 1,000 classes each: file k imports file k+1 (found by the same-name rule);
// its classes sit under classes of file k+1 and its 10 predicates use classes of several files.
std::string writeImportChain() {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "ogsgg-bench-import-chain";
  std::filesystem::create_directories(dir);
  const int files = 5, perFile = 1000, predicates = 10;
  for (int k = 0; k < files; ++k) {
    std::string ttl = "@prefix : <http://example.org/chain#> .\n@prefix owl: <http://www.w3.org/2002/07/owl#> .\n"
                      "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n";
    ttl += "<http://example.org/chain/chain_" + std::to_string(k) + "> a owl:Ontology";
    if (k + 1 < files) ttl += " ; owl:imports <http://example.org/chain/chain_" + std::to_string(k + 1) + ">";
    ttl += " .\n";
    auto name = [](int file, int i) { return ":C" + std::to_string(file) + "_" + std::to_string(i); };
    for (int i = 0; i < perFile; ++i) {
      ttl += name(k, i) + " a owl:Class";
      if (k + 1 < files) ttl += " ; rdfs:subClassOf " + name(k + 1, (i * 7) % perFile);
      else if (i >= 10) ttl += " ; rdfs:subClassOf " + name(k, i % 10);
      ttl += " .\n";
    }
    for (int p = 0; p < predicates; ++p) {
      const int other = (k + 1 + p) % files;
      ttl += ":p" + std::to_string(k) + "_" + std::to_string(p) + " a owl:ObjectProperty ; rdfs:domain [ owl:unionOf ( " +
             name(other, p) + " " + name(files - 1, p % 10) + " ) ] ; rdfs:range [ owl:complementOf " + name(other, p + 1) + " ] .\n";
    }
    std::ofstream(dir / ("chain_" + std::to_string(k) + ".ttl")) << ttl;
  }
  return (dir / "chain_0.ttl").string();
}

void BM_ImportChain5x1000LoadAndMainTensor(benchmark::State& state) {
  const std::string path = writeImportChain();
  OntologyLoadOptions options;
  options.useEnvironment = false;
  for (auto _ : state) {
    auto onto = Ontology::load(path, options);
    if (!onto || onto->files().size() != 5) {
      state.SkipWithError("the import chain did not load");
      return;
    }
    ConstraintTensor c = ConstraintTensor::build(*onto, onto->ownClasses());
    benchmark::DoNotOptimize(c.countAllowed());
    state.counters["loaded_classes"] = static_cast<double>(onto->declaredClasses().size());
    state.counters["main_classes"] = c.classCount();
    state.counters["predicates"] = c.predicateCount();
  }
}

// The ontology's declared classes and its predicates, by label, as a dataset would name them.
std::pair<Vocabulary, Vocabulary> vocabulariesOf(const Ontology& onto) {
  std::vector<std::string> classNames, predicateNames;
  for (int c : onto.declaredClasses()) classNames.push_back(onto.classes()[static_cast<size_t>(c)].label);
  for (const auto& p : onto.properties()) predicateNames.push_back(p.label);
  return {Vocabulary(classNames), Vocabulary(predicateNames)};
}

// The studio's live validation: an image of 200 boxes and 2,000 triplets (teresa.owl's classes and
// predicates, drawn at random, so many violate something) re-validated after one edit. Goal: < 5 ms.
void BM_RevalidateLargeImage(benchmark::State& state) {
  auto onto = Ontology::load(OGSGG_SOURCE_DIR "/ontologies/teresa.owl");
  if (!onto) std::abort();
  const auto [classes, predicates] = vocabulariesOf(*onto);
  const Reasoner reasoner(*onto, SceneBinding::bind(*onto, classes, predicates));
  SceneGraph g;
  g.width = 640;
  g.height = 480;
  unsigned x = 12345;
  auto next = [&x](unsigned n) { x = x * 1103515245u + 12345u; return static_cast<int>((x >> 8) % n); };
  for (int i = 0; i < 200; ++i) g.objects.push_back({next(static_cast<unsigned>(classes.size())), {1.0 * next(600), 1.0 * next(440), 30, 30}});
  while (g.triplets.size() < 2000) {
    const int s = next(200), o = next(200);
    if (s != o) g.addTriplet({s, next(static_cast<unsigned>(predicates.size())), o});
  }
  size_t found = 0;
  for (auto _ : state) {
    g.objects[static_cast<size_t>(next(200))].cls = next(static_cast<unsigned>(classes.size()));  // the edit
    found = reasoner.violations(g).size();
    benchmark::DoNotOptimize(found);
  }
  state.counters["violations"] = static_cast<double>(found);
}

// The closure of a large image where a property chain applies (kitchen-restrictions.ttl: on ∘ in ⊑ in), under
// both semantics (arg 1: restrictions, 0: paper, where the chain is not used): 200 objects, 1,000 random
// "on" and 1,000 random "in" triplets. The chain may add up to 200² facts.
void BM_ClosureWithAChain(benchmark::State& state) {
  auto onto = Ontology::load(OGSGG_SOURCE_DIR "/tests/data/ontology/kitchen-restrictions.ttl");
  if (!onto) std::abort();
  const auto [classes, predicates] = vocabulariesOf(*onto);
  const Reasoner reasoner(*onto, SceneBinding::bind(*onto, classes, predicates), state.range(0) ? Semantics::Restrictions : Semantics::Paper);
  SceneGraph g;
  unsigned x = 777;
  auto next = [&x](unsigned n) { x = x * 1103515245u + 12345u; return static_cast<int>((x >> 8) % n); };
  for (int i = 0; i < 200; ++i) g.objects.push_back({next(static_cast<unsigned>(classes.size())), {1.0 * next(600), 1.0 * next(440), 30, 30}});
  const int on = *predicates.find("on"), in = *predicates.find("in");
  for (int k = 0; g.triplets.size() < 2000; ++k) {
    const int s = next(200), o = next(200);
    if (s != o) g.addTriplet({s, k % 2 ? on : in, o});
  }
  size_t triplets = 0;
  for (auto _ : state) {
    triplets = reasoner.closure(g).triplets.size();
    benchmark::DoNotOptimize(triplets);
  }
  state.counters["triplets"] = static_cast<double>(triplets);
}

BENCHMARK(BM_RevalidateLargeImage)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ClosureWithAChain)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TeresaLoadAndTensor)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TeleportaLoadAndTensor)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PizzaLoadAndTensor)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Generated2000ParseAndLoad)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Generated2000Tensor)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Generated2000RowLookup);
BENCHMARK(BM_ImportChain5x1000LoadAndMainTensor)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
