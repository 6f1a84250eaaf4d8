#include "core/scene/formats/ogsgg_json.h"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <unordered_map>

#include <nlohmann/json.hpp>
#include <simdjson.h>

#include "core/util/atomic_file.h"
#include "core/util/text.h"
#include "core/util/xz.h"

namespace ogsgg {
namespace {

namespace fs = std::filesystem;
using simdjson::dom::array;
using simdjson::dom::element;
using simdjson::dom::object;

Result<std::string> readMaybeXz(const std::string& path) {
  std::string bytes;
  if (!fs::exists(path)) return makeFileError(path, "no such file");
  if (!readFile(path, bytes)) return makeFileError(path, "cannot be read");
  if (!hasXzMagic(bytes)) return bytes;
  auto plain = decompressXz(bytes);
  if (!plain) return makeFileError(path, plain.error().message);
  return std::move(plain).value();
}

Error fieldError(const std::string& file, const std::string& field, const std::string& message) {
  Error e = makeFileError(file, message);
  e.field = field;
  return e;
}

// simdjson says what is wrong but not where; nlohmann finds the place (only on this error path).
Error syntaxError(const std::string& text, const std::string& file) {
  try {
    (void)nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const size_t at = std::min(e.byte > 0 ? e.byte - 1 : 0, text.size());
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
    std::string why = e.what();
    if (auto pos = why.find("syntax error"); pos != std::string::npos) why = why.substr(pos);
    return makeFileError(file, "is not valid JSON: " + why, line);
  }
  return makeFileError(file, "is not valid JSON");
}

std::string stemOf(const std::string& datasetPath) {
  std::string stem = fs::path(datasetPath).filename().string();
  for (const char* ext : {".xz", ".json"})
    if (stem.size() > std::strlen(ext) && stem.ends_with(ext)) stem.resize(stem.size() - std::strlen(ext));
  return stem;
}

Result<Vocabulary> readNames(const nlohmann::json& names, const std::string& file, const char* key) {
  if (!names.contains(key) || !names[key].is_array())
    return fieldError(file, key, std::string("missing the list \"") + key + "\"");
  Vocabulary vocab;
  for (size_t i = 0; i < names[key].size(); ++i) {
    const nlohmann::json& n = names[key][i];
    const std::string field = std::string(key) + "[" + std::to_string(i) + "]";
    if (!n.is_string()) return fieldError(file, field, "is not a string");
    if (vocab.find(n.get<std::string>())) return fieldError(file, field, "repeats the name \"" + n.get<std::string>() + "\"");
    vocab.add(n.get<std::string>());
  }
  return vocab;
}

// Reads one integer field; error text names the field path.
bool intField(object obj, const char* key, int64_t& out) {
  element e;
  if (obj[key].get(e) != simdjson::SUCCESS) return false;
  if (e.get_int64().get(out) == simdjson::SUCCESS) return true;
  double d;
  if (e.get_double().get(d) == simdjson::SUCCESS && d == static_cast<double>(static_cast<int64_t>(d))) {
    out = static_cast<int64_t>(d);
    return true;
  }
  return false;
}

void appendNumber(std::string& out, double v) {
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, end);
}

void appendInt(std::string& out, long long v) {
  char buf[24];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, end);
}

void appendJsonString(std::string& out, const std::string& s) { out += nlohmann::json(s).dump(); }

}  // namespace

std::string defaultNamesPath(const std::string& datasetPath) {
  const fs::path p(datasetPath);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  const std::string stem = stemOf(datasetPath);
  std::vector<std::string> candidates{stem + "-names.json", stem + "-names.json.xz"};
  // The paper's files: "teresa-test.json" and "vg-train.json" share "teresa-names.json" / "vg-names.json".
  if (auto dash = stem.rfind('-'); dash != std::string::npos) {
    candidates.push_back(stem.substr(0, dash) + "-names.json");
    candidates.push_back(stem.substr(0, dash) + "-names.json.xz");
  }
  for (const std::string& candidate : candidates)
    if (fs::exists(dir / candidate)) return (dir / candidate).string();
  return (dir / "names.json").string();
}

std::string namesPathFor(const std::string& datasetPath) {
  const fs::path p(datasetPath);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path();
  return (dir / (stemOf(datasetPath) + "-names.json")).string();
}

Result<Dataset> parseOgsggJson(const std::string& datasetText, const std::string& namesText, const std::string& datasetName,
                               const std::string& namesName) {
  nlohmann::json names;
  try {
    names = nlohmann::json::parse(namesText);
  } catch (const nlohmann::json::parse_error& e) {
    return makeFileError(namesName, std::string("is not valid JSON: ") + e.what());
  }
  if (!names.is_object()) return makeFileError(namesName, "must hold a JSON object {objs, attrs, rels}");
  Dataset ds;
  auto classes = readNames(names, namesName, "objs");
  if (!classes) return classes.error();
  auto predicates = readNames(names, namesName, "rels");
  if (!predicates) return predicates.error();
  ds.classes = std::move(classes).value();
  ds.predicates = std::move(predicates).value();

  simdjson::dom::parser parser;
  element doc;
  if (parser.parse(datasetText).get(doc) != simdjson::SUCCESS) return syntaxError(datasetText, datasetName);
  array images;
  if (doc.get_array().get(images) != simdjson::SUCCESS) return makeFileError(datasetName, "must hold a JSON list of images");
  ds.images.reserve(images.size());
  size_t i = 0;
  for (element imgElement : images) {
    const std::string where = "[" + std::to_string(i++) + "]";
    object img;
    if (imgElement.get_object().get(img) != simdjson::SUCCESS) return fieldError(datasetName, where, "is not an object");
    SceneGraph g;
    element idElement;
    int64_t idNumber;
    std::string_view idText;
    if (img["id"].get(idElement) != simdjson::SUCCESS) return fieldError(datasetName, where + ".id", "missing or not an integer or string");
    if (idElement.get_int64().get(idNumber) == simdjson::SUCCESS) g.id = std::to_string(idNumber);
    else if (idElement.get_string().get(idText) == simdjson::SUCCESS) g.id = std::string(idText);
    else return fieldError(datasetName, where + ".id", "missing or not an integer or string");
    int64_t w, h;
    if (!intField(img, "w", w)) return fieldError(datasetName, where + ".w", "missing or not an integer");
    if (!intField(img, "h", h)) return fieldError(datasetName, where + ".h", "missing or not an integer");
    if (w <= 0 || h <= 0) return fieldError(datasetName, where, "image size must be positive");
    g.width = static_cast<int>(w);
    g.height = static_cast<int>(h);
    array objs;
    if (img["objs"].get_array().get(objs) != simdjson::SUCCESS) return fieldError(datasetName, where + ".objs", "missing list");
    g.objects.reserve(objs.size());
    size_t k = 0;
    for (element oe : objs) {
      const auto ow = [&] { return where + ".objs[" + std::to_string(k) + "]"; };
      object o;
      int64_t v;
      if (oe.get_object().get(o) != simdjson::SUCCESS || !intField(o, "v", v))
        return fieldError(datasetName, ow() + ".v", "missing or not an integer");
      if (v < 0 || v >= ds.classes.size())
        return fieldError(datasetName, ow() + ".v",
                          "class id " + std::to_string(v) + " is outside the " + std::to_string(ds.classes.size()) + " classes of " + namesName);
      array bb;
      if (o["bb"].get_array().get(bb) != simdjson::SUCCESS || bb.size() != 4) return fieldError(datasetName, ow() + ".bb", "must be [x, y, w, h]");
      double c[4];
      int n = 0;
      for (element ce : bb) {
        if (ce.get_double().get(c[n]) != simdjson::SUCCESS) {
          int64_t asInt;
          if (ce.get_int64().get(asInt) != simdjson::SUCCESS) return fieldError(datasetName, ow() + ".bb", "must hold four numbers");
          c[n] = static_cast<double>(asInt);
        }
        ++n;
      }
      if (c[2] <= 0 || c[3] <= 0) return fieldError(datasetName, ow() + ".bb", "box width and height must be positive");
      g.objects.push_back({static_cast<int>(v), {c[0], c[1], c[2], c[3]}});
      ++k;
    }
    array rels;
    const auto relsResult = img["rels"];
    if (relsResult.error() == simdjson::SUCCESS) {
      if (relsResult.get_array().get(rels) != simdjson::SUCCESS) return fieldError(datasetName, where + ".rels", "is not a list");
      k = 0;
      const int n = static_cast<int>(g.objects.size());
      for (element re : rels) {
        const auto rw = [&] { return where + ".rels[" + std::to_string(k) + "]"; };
        object r;
        int64_t si, di;
        if (re.get_object().get(r) != simdjson::SUCCESS) return fieldError(datasetName, rw(), "is not an object");
        if (!intField(r, "si", si)) return fieldError(datasetName, rw() + ".si", "missing or not an integer");
        if (!intField(r, "di", di)) return fieldError(datasetName, rw() + ".di", "missing or not an integer");
        if (si < 0 || si >= n || di < 0 || di >= n)
          return fieldError(datasetName, rw(), "object index out of range (the image has " + std::to_string(n) + " objects)");
        for (const char* key : {"sv", "dv"}) {
          element ve;
          if (r[key].get(ve) != simdjson::SUCCESS) continue;
          const int64_t idx = key[0] == 's' ? si : di;
          int64_t cls;
          if (!intField(r, key, cls) || cls != g.objects[static_cast<size_t>(idx)].cls)
            return fieldError(datasetName, rw() + "." + key, "does not match the class of object " + std::to_string(idx));
        }
        array preds;
        if (r["v"].get_array().get(preds) != simdjson::SUCCESS) return fieldError(datasetName, rw() + ".v", "missing list of predicates");
        for (element pe : preds) {
          int64_t p;
          if (pe.get_int64().get(p) != simdjson::SUCCESS || p < 0 || p >= ds.predicates.size())
            return fieldError(datasetName, rw() + ".v",
                              "predicate id outside the " + std::to_string(ds.predicates.size()) + " predicates of " + namesName);
          g.addTriplet({static_cast<int>(si), static_cast<int>(p), static_cast<int>(di)});
        }
        ++k;
      }
    }
    object tags;
    if (img["tags"].get_object().get(tags) == simdjson::SUCCESS)
      for (auto field : tags) {
        std::string_view value;
        if (field.value.get_string().get(value) == simdjson::SUCCESS) g.tags.emplace(std::string(field.key), std::string(value));
      }
    ds.images.push_back(std::move(g));
  }
  return ds;
}

Result<Dataset> readOgsggJson(const std::string& datasetPath, const std::string& namesPath) {
  auto names = readMaybeXz(namesPath);
  if (!names) return names.error();
  auto data = readMaybeXz(datasetPath);
  if (!data) return data.error();
  return parseOgsggJson(*data, *names, datasetPath, namesPath);
}

std::string writeOgsggJsonImages(const Dataset& dataset) {
  std::string out = "[";
  out.reserve(dataset.images.size() * 400);
  bool firstImage = true;
  for (const SceneGraph& g : dataset.images) {
    out += firstImage ? "\n" : ",\n";
    firstImage = false;
    out += "{\"id\":";
    long long numeric = 0;
    auto [end, ec] = std::from_chars(g.id.data(), g.id.data() + g.id.size(), numeric);
    if (!g.id.empty() && ec == std::errc() && end == g.id.data() + g.id.size()) appendInt(out, numeric);
    else appendJsonString(out, g.id);
    out += ",\"w\":";
    appendInt(out, g.width);
    out += ",\"h\":";
    appendInt(out, g.height);
    out += ",\"objs\":[";
    for (size_t i = 0; i < g.objects.size(); ++i) {
      const SceneObject& o = g.objects[i];
      out += i ? ",{\"v\":" : "{\"v\":";
      appendInt(out, o.cls);
      out += ",\"bb\":[";
      appendNumber(out, o.box.x);
      out += ',';
      appendNumber(out, o.box.y);
      out += ',';
      appendNumber(out, o.box.w);
      out += ',';
      appendNumber(out, o.box.h);
      out += "]}";
    }
    out += "],\"rels\":[";
    // Predicates grouped by ordered pair, pairs in first-appearance order.
    std::vector<std::pair<std::pair<int, int>, std::vector<int>>> pairs;
    for (const Triplet& t : g.triplets) {
      auto it = std::find_if(pairs.begin(), pairs.end(), [&](const auto& e) { return e.first == std::make_pair(t.s, t.o); });
      if (it == pairs.end()) pairs.push_back({{t.s, t.o}, {t.p}});
      else it->second.push_back(t.p);
    }
    for (size_t i = 0; i < pairs.size(); ++i) {
      const auto& [pair, preds] = pairs[i];
      out += i ? ",{\"si\":" : "{\"si\":";
      appendInt(out, pair.first);
      out += ",\"sv\":";
      appendInt(out, g.objects[static_cast<size_t>(pair.first)].cls);
      out += ",\"di\":";
      appendInt(out, pair.second);
      out += ",\"dv\":";
      appendInt(out, g.objects[static_cast<size_t>(pair.second)].cls);
      out += ",\"v\":[";
      for (size_t k = 0; k < preds.size(); ++k) {
        if (k) out += ',';
        appendInt(out, preds[k]);
      }
      out += "]}";
    }
    out += "]";
    if (!g.tags.empty()) out += ",\"tags\":" + nlohmann::json(g.tags).dump();
    out += "}";
  }
  out += "\n]\n";
  return out;
}

std::string writeOgsggJsonNames(const Dataset& dataset) {
  nlohmann::json names{{"objs", dataset.classes.names()}, {"attrs", nlohmann::json::array()}, {"rels", dataset.predicates.names()}};
  return names.dump(1) + "\n";
}

Status writeOgsggJson(const Dataset& dataset, const std::string& datasetPath, const std::string& namesPath) {
  auto save = [](const std::string& path, std::string text) -> Status {
    if (path.ends_with(".xz")) {
      auto packed = compressXz(text);
      if (!packed) return makeFileError(path, packed.error().message);
      text = std::move(packed).value();
    }
    return writeFileAtomic(path, text);
  };
  if (auto s = save(namesPath, writeOgsggJsonNames(dataset)); !s) return s;
  return save(datasetPath, writeOgsggJsonImages(dataset));
}

bool OgsggJsonFormat::canRead(const std::string& path) const {
  return !fs::is_directory(path) && (path.ends_with(".json") || path.ends_with(".json.xz")) &&
         fs::path(path).filename() != "VG-SGG-dicts.json" && fs::path(path).filename() != "image_data.json";
}

Result<Dataset> OgsggJsonFormat::read(const std::string& path, const DatasetReadOptions& options) const {
  return readOgsggJson(path, options.namesPath.empty() ? defaultNamesPath(path) : options.namesPath);
}

Status OgsggJsonFormat::write(const Dataset& dataset, const std::string& path) const {
  return writeOgsggJson(dataset, path, namesPathFor(path));
}

}  // namespace ogsgg
