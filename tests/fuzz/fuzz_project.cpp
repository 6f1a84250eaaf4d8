// The studio's .ogsgg-project file (Qt's JSON reader and our field checks); what was read must write.
#include "tests/fuzz/fuzz_support.h"
#include "widgets/shell/project_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = ogsgg::fuzz::fileWith(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.ogsgg-project");
  QString error;
  const auto project = ogsgg::Project::read(QString::fromStdString(path), &error);
  if (project) (void)project->write(QString::fromStdString(ogsgg::fuzz::scratch() + "/again.ogsgg-project"), &error);
  return 0;
}
