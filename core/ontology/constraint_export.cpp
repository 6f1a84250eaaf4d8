#include "core/ontology/constraint_export.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "core/util/atomic_file.h"
#include "core/util/npy.h"
#include "core/util/xz.h"

namespace ogsgg {
namespace {

// Collects the output in memory, for the string form.
class StringSink {
 public:
  explicit StringSink(std::string& s) : m_s(s) {}
  void write(std::string_view b) { m_s.append(b); }
  void put(char c) { m_s.push_back(c); }

 private:
  std::string& m_s;
};

// The objects o with any allowed cell (s, o, ·), in order, for one subject after another: the union of
// the objects in the range of each predicate whose domain s satisfies, so the work follows the cells,
// not classes² (60,000 classes are 3.6 billion pairs).
class ObjectsOfSubject {
 public:
  explicit ObjectsOfSubject(const ConstraintTensor& t) : m_t(t), m_inRange(static_cast<size_t>(t.predicateCount())), m_seen(static_cast<size_t>(t.classCount()), 0) {
    for (int o = 0; o < t.classCount(); ++o)
      for (size_t w = 0; w < t.rowWordCount(); ++w)
        for (uint64_t bits = t.rangeBits(o, w); bits; bits &= bits - 1) m_inRange[w * 64 + static_cast<size_t>(__builtin_ctzll(bits))].push_back(o);
  }
  const std::vector<int>& of(int s) {
    for (int o : m_objects) m_seen[static_cast<size_t>(o)] = 0;
    m_objects.clear();
    for (size_t w = 0; w < m_t.rowWordCount(); ++w)
      for (uint64_t bits = m_t.domainBits(s, w); bits; bits &= bits - 1)
        for (int o : m_inRange[w * 64 + static_cast<size_t>(__builtin_ctzll(bits))])
          if (!m_seen[static_cast<size_t>(o)]) {
            m_seen[static_cast<size_t>(o)] = 1;
            m_objects.push_back(o);
          }
    std::sort(m_objects.begin(), m_objects.end());
    return m_objects;
  }

 private:
  const ConstraintTensor& m_t;
  std::vector<std::vector<int>> m_inRange;  // per predicate, the objects in its range
  std::vector<char> m_seen;
  std::vector<int> m_objects;
};

// The axes' labels and IRIs as JSON strings.
struct Axes {
  std::vector<std::string> classes, classIris, predicates, predicateIris;
  Axes(const Ontology& onto, const ConstraintTensor& tensor) {
    for (int c : tensor.ontologyClasses()) {
      classes.push_back(nlohmann::json(onto.cls(c).label).dump());
      classIris.push_back(nlohmann::json(onto.cls(c).iri).dump());
    }
    for (const ObjectProperty& p : onto.properties()) {
      predicates.push_back(nlohmann::json(p.label).dump());
      predicateIris.push_back(nlohmann::json(p.iri).dump());
    }
  }
  template <typename Sink>
  void writeTo(Sink& out) const {
    auto list = [&](const char* key, const std::vector<std::string>& items) {
      out.write(key);
      for (size_t i = 0; i < items.size(); ++i) {
        if (i) out.write(", ");
        out.write(items[i]);
      }
      out.write("]");
    };
    list("{\"classes\": [", classes);
    list(",\n \"class_iris\": [", classIris);
    list(",\n \"predicates\": [", predicates);
    list(",\n \"predicate_iris\": [", predicateIris);
  }
};

template <typename Sink>
void jsonTo(const Ontology& onto, const ConstraintTensor& tensor, Sink& out) {
  const Axes axes(onto, tensor);
  const std::vector<std::string>& classes = axes.classes;
  const std::vector<std::string>& predicates = axes.predicates;
  axes.writeTo(out);
  out.write(",\n \"allowed\": [");
  bool first = true;
  const int n = tensor.classCount();
  const size_t W = tensor.rowWordCount();
  ObjectsOfSubject objects(tensor);
  for (int s = 0; s < n; ++s) {
    for (int o : objects.of(s)) {
      for (size_t w = 0; w < W; ++w)
        for (uint64_t bits = tensor.rowWord(s, o, w); bits; bits &= bits - 1) {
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
  ObjectsOfSubject objects(tensor);
  for (size_t s = 0; s < n; ++s) {
    std::fill(row.begin(), row.end(), '\0');
    for (int o : objects.of(static_cast<int>(s)))
      for (size_t w = 0; w < tensor.rowWordCount(); ++w)
        for (uint64_t bits = tensor.rowWord(static_cast<int>(s), o, w); bits; bits &= bits - 1) {
          const size_t p = w * 64 + static_cast<size_t>(__builtin_ctzll(bits));
          char& cell = row[static_cast<size_t>(o) * width + (packed ? p / 8 : p)];
          cell = packed ? static_cast<char>(static_cast<unsigned char>(cell) | (0x80u >> (p % 8))) : char{1};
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

// The .npy or .npy.xz file alone.
static Status writeConstraintsArray(const ConstraintTensor& tensor, const std::string& path, NpyLayout layout, bool xz);

std::string constraintAxesJson(const Ontology& onto, const ConstraintTensor& tensor) {
  std::string s;
  StringSink sink(s);
  Axes(onto, tensor).writeTo(sink);
  return s + "}\n";
}

std::string constraintNamesPathFor(const std::string& npyPath) {
  const std::string stem = npyPath.ends_with(".npy.xz") ? npyPath.substr(0, npyPath.size() - 7) : npyPath.substr(0, npyPath.size() - 4);
  return stem + "-names.json";
}

Status writeConstraints(const Ontology& onto, const ConstraintTensor& tensor, const std::string& path, NpyLayout layout) {
  const bool json = path.ends_with(".json"), xz = path.ends_with(".npy.xz");
  if (!json && !xz && !path.ends_with(".npy")) return makeFileError(path, "unknown output type: use .json, .npy or .npy.xz");
  if (json) {
    auto out = BufferedOutput::toFile(path);
    if (!out) return out.error();
    writeConstraintsJson(onto, tensor, **out);
    return (*out)->finish();
  }
  if (auto s = writeConstraintsArray(tensor, path, layout, xz); !s) return s;
  // The array's axes beside it (an array alone does not say which class is which).
  return writeFileAtomic(constraintNamesPathFor(path), constraintAxesJson(onto, tensor));
}

static Status writeConstraintsArray(const ConstraintTensor& tensor, const std::string& path, NpyLayout layout, bool xz) {
  auto out = BufferedOutput::toFile(path);
  if (!out) return out.error();
  if (xz) {
    // Compressed as it is made: a tensor of 4 GB is never held (issue 28).
    BufferedOutput& file = **out;
    auto encoder = XzWriter::start([&file](std::string_view piece) { file.write(piece); });
    if (!encoder) return makeFileError(path, encoder.error().message);
    npyTo(tensor, layout, **encoder);
    if (auto s = (*encoder)->finish(); !s) return makeFileError(path, s.error().message);
    return file.finish();
  }
  writeConstraintsNpy(tensor, layout, **out);
  return (*out)->finish();
}

}  // namespace ogsgg
