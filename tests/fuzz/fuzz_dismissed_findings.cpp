// Dismissed findings (DATASET.dismissed.json beside a dataset, `ogsgg review --dismissed`): whatever parses must write
// and read back the same.
#include "core/curate/dismissed_findings.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto d = ogsgg::DismissedFindings::parse(text, "fuzz.json");
  if (!d) return 0;
  const std::string written = d->json();
  auto back = ogsgg::DismissedFindings::parse(written, "written.json");
  if (!back || back->json() != written || back->size() != d->size()) __builtin_trap();
  return 0;
}
