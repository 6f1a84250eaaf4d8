#include "core/detect/onnx_check.h"

#include <cstdint>
#include <vector>

#include "core/util/text.h"

namespace ogsgg {
namespace {

// The protobuf wire format, read with every length checked against what is left.
struct Reader {
  std::string_view data;
  size_t at = 0;
  bool done() const { return at >= data.size(); }
  bool varint(uint64_t& v) {
    v = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      if (at >= data.size()) return false;
      const auto byte = static_cast<uint8_t>(data[at++]);
      v |= static_cast<uint64_t>(byte & 0x7f) << shift;
      if (!(byte & 0x80)) return true;
    }
    return false;
  }
  // A little-endian fixed32 / fixed64.
  bool fixed(size_t bytes, uint64_t& v) {
    if (data.size() - at < bytes) return false;
    v = 0;
    for (size_t k = bytes; k-- > 0;) v = v << 8 | static_cast<uint8_t>(data[at + k]);
    at += bytes;
    return true;
  }
};

struct Field {
  int number = 0, wire = 0;
  uint64_t value = 0;     // varint, fixed32, fixed64
  std::string_view bytes;  // length-delimited
};

struct Walk {
  const std::string& file;
  Status fail(const std::string& what) const { return makeFileError(file, what); }
  Status notOnnx(const std::string& where) const { return fail(where + ": the protobuf is broken (cut short, or not an ONNX model)"); }

  // Calls `each(field)` for every field of a message; stops at the first error.
  template <class F>
  Status fields(std::string_view message, const std::string& where, F&& each) const {
    Reader r{message};
    while (!r.done()) {
      uint64_t key = 0;
      if (!r.varint(key)) return notOnnx(where);
      Field f;
      f.number = static_cast<int>(key >> 3);
      f.wire = static_cast<int>(key & 7);
      switch (f.wire) {
        case 0:
          if (!r.varint(f.value)) return notOnnx(where);
          break;
        case 1:
          if (!r.fixed(8, f.value)) return notOnnx(where);
          break;
        case 2: {
          uint64_t n = 0;
          if (!r.varint(n) || n > r.data.size() - r.at) return notOnnx(where);
          f.bytes = r.data.substr(r.at, static_cast<size_t>(n));
          r.at += static_cast<size_t>(n);
          break;
        }
        case 5:
          if (!r.fixed(4, f.value)) return notOnnx(where);
          break;
        default: return notOnnx(where);
      }
      if (f.number == 0) return notOnnx(where);
      if (Status s = each(f); !s) return s;
    }
    return okStatus();
  }

  // A repeated integer field, packed (wire 2) or not (wire 0), appended to out.
  Status integers(const Field& f, const std::string& where, std::vector<int64_t>& out) const {
    if (f.wire == 0) {
      out.push_back(static_cast<int64_t>(f.value));
      return okStatus();
    }
    if (f.wire != 2) return notOnnx(where);
    Reader r{f.bytes};
    while (!r.done()) {
      uint64_t v = 0;
      if (!r.varint(v)) return notOnnx(where);
      out.push_back(static_cast<int64_t>(v));
    }
    return okStatus();
  }

  Status tensor(std::string_view message, const std::string& where) const {
    std::vector<int64_t> dims;
    int64_t type = 0, counted = -1;  // counted: elements in a typed data field
    std::string name;
    bool raw = false, external = false;
    size_t rawBytes = 0;
    Status st = fields(message, where, [&](const Field& f) -> Status {
      switch (f.number) {
        case 1: return integers(f, where, dims);
        case 2: type = static_cast<int64_t>(f.value); return okStatus();
        case 8: name = std::string(f.bytes); return okStatus();
        case 9: raw = true; rawBytes = f.bytes.size(); return okStatus();
        case 13: external = true; return okStatus();
        case 14: external = external || f.value == 1; return okStatus();
        case 4:   // float_data (fixed32), packed or not
        case 10:  // double_data (fixed64)
          counted = std::max<int64_t>(counted, 0) + (f.wire == 2 ? static_cast<int64_t>(f.bytes.size() / (f.number == 4 ? 4 : 8)) : 1);
          return okStatus();
        case 5:   // int32_data
        case 7:   // int64_data
        case 11: {  // uint64_data
          std::vector<int64_t> v;
          if (Status s = integers(f, where, v); !s) return s;
          counted = std::max<int64_t>(counted, 0) + static_cast<int64_t>(v.size());
          return okStatus();
        }
        default: return okStatus();
      }
    });
    if (!st) return st;
    const std::string what = where + " \"" + printable(name, 60) + "\"";
    if (external) return fail(what + ": its data is in an external file; give a self-contained .onnx");
    int64_t elements = 1;
    std::string shape = "[";
    for (size_t i = 0; i < dims.size(); ++i) {
      shape += (i ? ", " : "") + std::to_string(dims[i]);
      if (dims[i] < 0 || dims[i] > (int64_t{1} << 31)) return fail(what + ": dim " + std::to_string(dims[i]) + " is out of range");
      if (dims[i] && elements > (int64_t{1} << 40) / dims[i]) return fail(what + ": its dims claim more than 2^40 elements");
      elements *= dims[i];
    }
    shape += "]";
    static const int widths[] = {0, 4, 1, 1, 2, 2, 4, 8, 0, 1, 2, 8, 4, 8, 8, 16, 2};  // by TensorProto.DataType
    const int width = type >= 1 && type <= 16 ? widths[type] : 0;
    if (type == 8) return okStatus();  // strings: no fixed size to check
    if (width == 0) return fail(what + ": data type " + std::to_string(type) + " is not one ONNX defines");
    if (raw) {
      if (static_cast<uint64_t>(rawBytes) != static_cast<uint64_t>(elements) * static_cast<uint64_t>(width))
        return fail(what + ": dims " + shape + " claim " + std::to_string(elements) + " elements (" + std::to_string(elements * width) +
                    " bytes), but its data holds " + std::to_string(rawBytes) + " bytes");
    } else if (counted >= 0) {
      if (counted != elements)
        return fail(what + ": dims " + shape + " claim " + std::to_string(elements) + " elements, but its data holds " + std::to_string(counted));
    } else if (elements > 0) {
      return fail(what + ": dims " + shape + " claim " + std::to_string(elements) + " elements, but it has no data");
    }
    return okStatus();
  }

  // An attribute of a node: its name, its INT / INTS values, and any graphs it holds (If, Loop, Scan bodies).
  Status attribute(std::string_view message, const std::string& where, const std::string& op, int depth) const {
    std::string name;
    std::vector<int64_t> values;
    std::vector<std::string_view> graphs;
    Status st = fields(message, where, [&](const Field& f) -> Status {
      switch (f.number) {
        case 1: name = std::string(f.bytes); return okStatus();
        case 3: values.push_back(static_cast<int64_t>(f.value)); return okStatus();  // i
        case 8: return integers(f, where, values);                                   // ints
        case 5: return tensor(f.bytes, where + " tensor");                            // t
        case 6: graphs.push_back(f.bytes); return okStatus();                          // g
        case 11: graphs.push_back(f.bytes); return okStatus();                         // graphs
        default: return okStatus();
      }
    });
    if (!st) return st;
    for (std::string_view g : graphs)
      if (Status s = graph(g, where + " graph", depth + 1); !s) return s;
    if (op != "Conv" && op != "ConvTranspose") return okStatus();
    struct Range {
      const char* name;
      int64_t lo, hi;
    };
    for (const Range& r : {Range{"group", 1, 65536}, Range{"kernel_shape", 1, 1024}, Range{"strides", 1, 1024}, Range{"dilations", 1, 1024},
                           Range{"pads", 0, 1024}, Range{"output_padding", 0, 1024}})
      if (name == r.name)
        for (int64_t v : values)
          if (v < r.lo || v > r.hi)
            return fail(where + " (" + op + ") " + name + "=" + std::to_string(v) + ": must be from " + std::to_string(r.lo) + " to " + std::to_string(r.hi));
    return okStatus();
  }

  Status node(std::string_view message, const std::string& where, int depth) const {
    std::string op, name;
    std::vector<std::string_view> attributes;
    Status st = fields(message, where, [&](const Field& f) -> Status {
      if (f.number == 3) name = std::string(f.bytes);
      if (f.number == 4) op = std::string(f.bytes);
      if (f.number == 5) attributes.push_back(f.bytes);
      return okStatus();
    });
    if (!st) return st;
    const std::string here = where + " \"" + printable(name, 60) + "\"";
    for (std::string_view a : attributes)
      if (Status s = attribute(a, here, op, depth); !s) return s;
    return okStatus();
  }

  Status graph(std::string_view message, const std::string& where, int depth) const {
    if (depth > 16) return fail(where + ": graphs nested more than 16 deep");
    bool any = false;
    Status st = fields(message, where, [&](const Field& f) -> Status {
      if (f.number == 1) {
        any = true;
        return node(f.bytes, where + " node", depth);
      }
      if (f.number == 5) return tensor(f.bytes, where + " initializer");
      return okStatus();
    });
    if (!st) return st;
    if (!any && depth == 0) return fail("its graph has no nodes");
    return okStatus();
  }
};

}  // namespace

Status checkOnnxModel(const std::string& file, std::string_view bytes) {
  const Walk walk{file};
  std::string_view graph;
  bool found = false;
  Status st = walk.fields(bytes, "the model", [&](const Field& f) -> Status {
    if (f.number == 7 && f.wire == 2) {
      graph = f.bytes;
      found = true;
    }
    return okStatus();
  });
  if (!st) return st;
  if (!found) return walk.fail("holds no graph: not an ONNX model");
  return walk.graph(graph, "graph", 0);
}

}  // namespace ogsgg
