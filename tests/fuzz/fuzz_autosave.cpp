// Crash recovery: the studio reopens a dataset from its autosave side files (the dataset, then after a
// "\n----\n" line its names file), binds it to the TERESA ontology and validates every image, then
// asks what the annotation view asks (violations, implied triplets, predicate options) and autosaves.
#include <QCoreApplication>

#include "tests/fuzz/fuzz_support.h"
#include "widgets/annotate/annotation_document.h"

namespace {

std::shared_ptr<const ogsgg::Ontology> teresa() {
  static const auto ontology = [] {
    auto loaded = ogsgg::Ontology::load(OGSGG_SOURCE_DIR "/ontologies/teresa.owl");
    if (!loaded) __builtin_trap();
    return std::make_shared<const ogsgg::Ontology>(std::move(loaded).value());
  }();
  return ontology;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static int argc = 1;
  static char name[] = "fuzz_autosave";
  static char* argv[] = {name, nullptr};
  static QCoreApplication app(argc, argv);
  auto [dataset, names] = ogsgg::fuzz::splitTwo(std::string_view(reinterpret_cast<const char*>(data), size));
  const std::string path = ogsgg::fuzz::fileWith("{}", "fuzz.json");
  ogsgg::fuzz::fileWith(dataset, "fuzz.json.autosave.json");
  ogsgg::fuzz::fileWith(names, "fuzz.json.autosave-names.json");
  ogsgg::AnnotationDocument doc;
  doc.setOntology(teresa());
  QString error;
  if (!doc.open(QString::fromStdString(path), QString::fromStdString(ogsgg::fuzz::scratch()), &error, true)) return 0;
  for (int i = 0; i < doc.imageCount(); ++i) {
    (void)doc.violations(i);
    (void)doc.implied(i);
    const int objects = static_cast<int>(doc.image(i).objects.size());
    for (int s = 0; s < objects && s < 4; ++s) {
      (void)doc.objectName(i, s);
      for (int o = 0; o < objects && o < 4; ++o)
        if (s != o) (void)doc.predicateOptions(i, s, o);
    }
  }
  doc.writeAutosave();
  return 0;
}
