// A TERESA folder: labels.txt, then "\n----\n", one image's YOLO file 1.txt, then "\n----\n", relations.txt.
#include "core/scene/formats/ogsgg_json.h"
#include "core/scene/formats/teresa_format.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto [labels, rest] = ogsgg::fuzz::splitTwo(std::string_view(reinterpret_cast<const char*>(data), size));
  auto [yolo, relations] = ogsgg::fuzz::splitTwo(rest);
  ogsgg::fuzz::fileWith(labels, "labels.txt");
  ogsgg::fuzz::fileWith(yolo, "1.txt");
  ogsgg::fuzz::fileWith(relations, "relations.txt");
  auto ds = ogsgg::TeresaFormat().read(ogsgg::fuzz::scratch(), {});
  if (ds) {
    (void)ogsgg::writeOgsggJsonImages(*ds);
    (void)ogsgg::writeOgsggJsonNames(*ds);
  }
  return 0;
}
