// A Darknet network as `ogsgg detect` reads it: the .cfg as our check reads it before OpenCV does
// (core/detect/darknet_cfg), any text, no crash, no hang, a refusal names a line; and, when the input also holds
// a .weights part ("\n----\n" between them) and the .cfg passed the check, the whole load (DnnDetector::load:
// OpenCV's importer, the parameter count against the weights' length, one forward pass). That second part runs
// for small networks only (every number at most 8, at most 12 sections, no [upsample]), so that one run stays
// well under the fuzzer's time limit; the check itself sees every input.
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

#include "core/detect/darknet_cfg.h"
#include "core/detect/dnn_detector.h"

namespace {

bool smallNetwork(const std::string& cfg) {
  if (cfg.find("upsample") != std::string::npos) return false;
  size_t sections = 0;
  for (char c : cfg) sections += c == '[';
  if (sections > 12) return false;
  for (size_t i = 0; i < cfg.size();) {
    if (!std::isdigit(static_cast<unsigned char>(cfg[i]))) {
      ++i;
      continue;
    }
    size_t j = i;
    while (j < cfg.size() && std::isdigit(static_cast<unsigned char>(cfg[j]))) ++j;
    if (j - i > 1 || cfg[i] > '8') return false;
    i = j;
  }
  return true;
}

void put(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const size_t cut = input.find("\n----\n");
  const std::string cfg = input.substr(0, cut);
  const ogsgg::Status st = ogsgg::checkDarknetCfg("fuzz.cfg", cfg);
  if (!st && st.error().line < 1) std::abort();
  if (!st || cut == std::string::npos || !smallNetwork(cfg)) return 0;
  static const std::string dir = [] {
    std::string d = "/tmp/ogsgg-fuzz-darknet-" + std::to_string(::getpid());
    ::mkdir(d.c_str(), 0700);
    return d;
  }();
  put(dir + "/n.cfg", cfg);
  put(dir + "/n.weights", input.substr(cut + 6));
  put(dir + "/n.names", "a\n");
  ogsgg::DetectorOptions o;
  o.model = dir + "/n.cfg";
  o.weights = dir + "/n.weights";
  o.names = dir + "/n.names";
  o.inputWidth = o.inputHeight = 32;
  (void)ogsgg::DnnDetector::load(o);
  return 0;
}
