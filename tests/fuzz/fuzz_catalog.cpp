// A Protégé catalog-v001.xml beside an importing file, and an import resolved through it.
#include "core/ontology/import_resolver.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ogsgg::fuzz::fileWith(std::string_view(reinterpret_cast<const char*>(data), size), "catalog-v001.xml");
  ogsgg::ImportResolver resolver({{}, false});
  (void)resolver.resolve("http://example.org/imported", ogsgg::fuzz::scratch());
  return 0;
}
