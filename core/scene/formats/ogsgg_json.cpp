#include "core/scene/formats/ogsgg_json.h"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>

#include "core/util/atomic_file.h"
#include "core/util/text.h"
#include "core/util/xz.h"

namespace ogsgg {
namespace {

using nlohmann::json;

Result<std::string> readMaybeXz(const std::string& path) {
  std::string bytes;
  if (!std::filesystem::exists(path)) return makeFileError(path, "no such file");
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

Result<Vocabulary> readNames(const json& names, const std::string& file, const char* key) {
  if (!names.contains(key) || !names[key].is_array())
    return fieldError(file, key, std::string("missing the list \"") + key + "\"");
  Vocabulary vocab;
  for (size_t i = 0; i < names[key].size(); ++i) {
    const json& n = names[key][i];
    const std::string field = std::string(key) + "[" + std::to_string(i) + "]";
    if (!n.is_string()) return fieldError(file, field, "is not a string");
    if (vocab.find(n.get<std::string>())) return fieldError(file, field, "repeats the name \"" + n.get<std::string>() + "\"");
    vocab.add(n.get<std::string>());
  }
  return vocab;
}

Result<int> intField(const json& obj, const char* key, const std::string& file, const std::string& where) {
  if (!obj.contains(key) || !obj[key].is_number_integer())
    return fieldError(file, where + "." + key, "missing or not an integer");
  return obj[key].get<int>();
}

}  // namespace

std::string defaultNamesPath(const std::string& datasetPath) {
  namespace fs = std::filesystem;
  fs::path p(datasetPath);
  std::string stem = p.filename().string();
  for (const char* ext : {".xz", ".json"})
    if (stem.size() > std::strlen(ext) && stem.ends_with(ext)) stem.resize(stem.size() - std::strlen(ext));
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  for (const std::string& candidate : {stem + "-names.json", stem + "-names.json.xz"})
    if (fs::exists(dir / candidate)) return (dir / candidate).string();
  return (dir / "names.json").string();
}

Result<Dataset> parseOgsggJson(const std::string& datasetText, const std::string& namesText,
                               const std::string& datasetName, const std::string& namesName) {
  json names, images;
  try {
    names = json::parse(namesText);
  } catch (const json::parse_error& e) {
    return makeFileError(namesName, std::string("is not valid JSON: ") + e.what());
  }
  try {
    images = json::parse(datasetText);
  } catch (const json::parse_error& e) {
    return makeFileError(datasetName, std::string("is not valid JSON: ") + e.what());
  }
  if (!names.is_object()) return makeFileError(namesName, "must hold a JSON object {objs, attrs, rels}");
  Dataset ds;
  auto classes = readNames(names, namesName, "objs");
  if (!classes) return classes.error();
  auto predicates = readNames(names, namesName, "rels");
  if (!predicates) return predicates.error();
  ds.classes = std::move(classes).value();
  ds.predicates = std::move(predicates).value();

  if (!images.is_array()) return makeFileError(datasetName, "must hold a JSON list of images");
  ds.images.reserve(images.size());
  for (size_t i = 0; i < images.size(); ++i) {
    const json& img = images[i];
    const std::string where = "[" + std::to_string(i) + "]";
    if (!img.is_object()) return fieldError(datasetName, where, "is not an object");
    SceneGraph g;
    if (img.contains("id") && img["id"].is_number_integer()) g.id = std::to_string(img["id"].get<long long>());
    else if (img.contains("id") && img["id"].is_string()) g.id = img["id"].get<std::string>();
    else return fieldError(datasetName, where + ".id", "missing or not an integer or string");
    auto w = intField(img, "w", datasetName, where);
    if (!w) return w.error();
    auto h = intField(img, "h", datasetName, where);
    if (!h) return h.error();
    if (*w <= 0 || *h <= 0) return fieldError(datasetName, where, "image size must be positive");
    g.width = *w;
    g.height = *h;
    if (!img.contains("objs") || !img["objs"].is_array()) return fieldError(datasetName, where + ".objs", "missing list");
    for (size_t k = 0; k < img["objs"].size(); ++k) {
      const json& o = img["objs"][k];
      const std::string ow = where + ".objs[" + std::to_string(k) + "]";
      auto v = intField(o, "v", datasetName, ow);
      if (!v) return v.error();
      if (*v < 0 || *v >= ds.classes.size())
        return fieldError(datasetName, ow + ".v", "class id " + std::to_string(*v) + " is outside the " +
                                                      std::to_string(ds.classes.size()) + " classes of " + namesName);
      if (!o.contains("bb") || !o["bb"].is_array() || o["bb"].size() != 4)
        return fieldError(datasetName, ow + ".bb", "must be [x, y, w, h]");
      for (const json& c : o["bb"])
        if (!c.is_number()) return fieldError(datasetName, ow + ".bb", "must hold four numbers");
      Box b{o["bb"][0].get<double>(), o["bb"][1].get<double>(), o["bb"][2].get<double>(), o["bb"][3].get<double>()};
      if (b.w <= 0 || b.h <= 0) return fieldError(datasetName, ow + ".bb", "box width and height must be positive");
      g.objects.push_back({*v, b});
    }
    if (img.contains("rels")) {
      if (!img["rels"].is_array()) return fieldError(datasetName, where + ".rels", "is not a list");
      for (size_t k = 0; k < img["rels"].size(); ++k) {
        const json& r = img["rels"][k];
        const std::string rw = where + ".rels[" + std::to_string(k) + "]";
        auto si = intField(r, "si", datasetName, rw);
        if (!si) return si.error();
        auto di = intField(r, "di", datasetName, rw);
        if (!di) return di.error();
        const int n = static_cast<int>(g.objects.size());
        if (*si < 0 || *si >= n || *di < 0 || *di >= n)
          return fieldError(datasetName, rw, "object index out of range (the image has " + std::to_string(n) + " objects)");
        for (const char* key : {"sv", "dv"}) {
          if (!r.contains(key)) continue;
          const int idx = key[0] == 's' ? *si : *di;
          if (!r[key].is_number_integer() || r[key].get<int>() != g.objects[static_cast<size_t>(idx)].cls)
            return fieldError(datasetName, rw + "." + key, "does not match the class of object " + std::to_string(idx));
        }
        if (!r.contains("v") || !r["v"].is_array()) return fieldError(datasetName, rw + ".v", "missing list of predicates");
        for (const json& p : r["v"]) {
          if (!p.is_number_integer() || p.get<int>() < 0 || p.get<int>() >= ds.predicates.size())
            return fieldError(datasetName, rw + ".v", "predicate id outside the " + std::to_string(ds.predicates.size()) +
                                                          " predicates of " + namesName);
          g.addTriplet({*si, p.get<int>(), *di});
        }
      }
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
  json out = json::array();
  for (const SceneGraph& g : dataset.images) {
    json img;
    char* end = nullptr;
    const long long numeric = std::strtoll(g.id.c_str(), &end, 10);
    if (!g.id.empty() && end && *end == '\0') img["id"] = numeric;
    else img["id"] = g.id;
    img["w"] = g.width;
    img["h"] = g.height;
    img["objs"] = json::array();
    for (const SceneObject& o : g.objects) img["objs"].push_back({{"v", o.cls}, {"bb", {o.box.x, o.box.y, o.box.w, o.box.h}}});
    // Group predicates by ordered pair, in first-appearance order.
    std::map<std::pair<int, int>, size_t> slot;
    img["rels"] = json::array();
    for (const Triplet& t : g.triplets) {
      auto [it, fresh] = slot.emplace(std::make_pair(t.s, t.o), img["rels"].size());
      if (fresh) {
        img["rels"].push_back({{"si", t.s}, {"sv", g.objects[static_cast<size_t>(t.s)].cls}, {"di", t.o},
                               {"dv", g.objects[static_cast<size_t>(t.o)].cls}, {"v", json::array()}});
      }
      img["rels"][it->second]["v"].push_back(t.p);
    }
    out.push_back(std::move(img));
  }
  return out.dump() + "\n";
}

std::string writeOgsggJsonNames(const Dataset& dataset) {
  json names{{"objs", dataset.classes.names()}, {"attrs", json::array()}, {"rels", dataset.predicates.names()}};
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

}  // namespace ogsgg
