#include "core/ontology/constraint_export.h"

#include <nlohmann/json.hpp>

#include "core/util/atomic_file.h"
#include "core/util/npy.h"
#include "core/util/xz.h"

namespace ogsgg {
namespace {

// Collects the output in memory: for the string form and for .npy.xz, whose compressor takes
// the whole array.
class StringSink {
 public:
  explicit StringSink(std::string& s) : m_s(s) {}
  void write(std::string_view b) { m_s.append(b); }
  void put(char c) { m_s.push_back(c); }

 private:
  std::string& m_s;
};

template <typename Sink>
void jsonTo(const Ontology& onto, const ConstraintTensor& tensor, Sink& out) {
  std::vector<std::string> classes, predicates;
  for (int c : tensor.ontologyClasses()) classes.push_back(nlohmann::json(onto.cls(c).label).dump());
  for (const ObjectProperty& p : onto.properties()) predicates.push_back(nlohmann::json(p.label).dump());
  auto list = [&](const char* key, const std::vector<std::string>& items) {
    out.write(key);
    for (size_t i = 0; i < items.size(); ++i) {
      if (i) out.write(", ");
      out.write(items[i]);
    }
    out.write("],\n");
  };
  list("{\"classes\": [", classes);
  list(" \"predicates\": [", predicates);
  out.write(" \"allowed\": [");
  bool first = true;
  const int n = tensor.classCount(), P = tensor.predicateCount();
  std::vector<uint64_t> words;
  for (int s = 0; s < n; ++s)
    for (int o = 0; o < n; ++o) {
      if (P <= 64)
        words.assign(1, tensor.row(s, o));
      else
        words = tensor.rowWords(s, o);
      for (size_t w = 0; w < words.size(); ++w)
        for (uint64_t bits = words[w]; bits; bits &= bits - 1) {
          const int p = static_cast<int>(w * 64) + __builtin_ctzll(bits);
          out.write(first ? "\n  [" : ",\n  [");
          first = false;
          out.write(classes[static_cast<size_t>(s)]);
          out.write(", ");
          out.write(predicates[static_cast<size_t>(p)]);
          out.write(", ");
          out.write(classes[static_cast<size_t>(o)]);
          out.put(']');
        }
    }
  out.write(first ? "]}\n" : "\n ]}\n");
}

template <typename Sink>
void npyTo(const ConstraintTensor& tensor, NpyLayout layout, Sink& out) {
  const size_t n = static_cast<size_t>(tensor.classCount()), P = static_cast<size_t>(tensor.predicateCount());
  const bool packed = layout == NpyLayout::PackedBits;
  const size_t width = packed ? (P + 7) / 8 : P;
  out.write(npyHeader(packed ? "|u1" : "|b1", {n, n, width}));
  std::string row(n * width, '\0');  // one subject at a time
  for (size_t s = 0; s < n; ++s) {
    std::fill(row.begin(), row.end(), '\0');
    for (size_t o = 0; o < n; ++o) {
      char* cell = row.data() + o * width;
      for (size_t p = 0; p < P; ++p) {
        if (!tensor.allowed(static_cast<int>(s), static_cast<int>(o), static_cast<int>(p))) continue;
        if (packed)
          cell[p / 8] = static_cast<char>(static_cast<unsigned char>(cell[p / 8]) | (0x80u >> (p % 8)));
        else
          cell[p] = 1;
      }
    }
    out.write(row);
  }
}

}  // namespace

void writeConstraintsJson(const Ontology& onto, const ConstraintTensor& tensor, BufferedOutput& out) {
  jsonTo(onto, tensor, out);
}

void writeConstraintsNpy(const ConstraintTensor& tensor, NpyLayout layout, BufferedOutput& out) {
  npyTo(tensor, layout, out);
}

std::string constraintsJson(const Ontology& onto, const ConstraintTensor& tensor) {
  std::string s;
  StringSink sink(s);
  jsonTo(onto, tensor, sink);
  return s;
}

Status writeConstraints(const Ontology& onto, const ConstraintTensor& tensor, const std::string& path, NpyLayout layout) {
  const bool json = path.ends_with(".json"), xz = path.ends_with(".npy.xz");
  if (!json && !xz && !path.ends_with(".npy")) return makeFileError(path, "unknown output type: use .json, .npy or .npy.xz");
  if (xz) {
    std::string bytes;
    StringSink sink(bytes);
    npyTo(tensor, layout, sink);
    auto packed = compressXz(bytes);
    if (!packed) return makeFileError(path, packed.error().message);
    return writeFileAtomic(path, *packed);
  }
  auto out = BufferedOutput::toFile(path);
  if (!out) return out.error();
  if (json)
    writeConstraintsJson(onto, tensor, **out);
  else
    writeConstraintsNpy(tensor, layout, **out);
  return (*out)->finish();
}

}  // namespace ogsgg
