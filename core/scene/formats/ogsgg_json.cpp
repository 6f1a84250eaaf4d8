#include "core/scene/formats/ogsgg_json.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <optional>
#include <unordered_map>

#include <nlohmann/json.hpp>
#include <simdjson.h>

#include "core/scene/formats/json_support.h"
#include "core/util/atomic_file.h"
#include "core/util/buffered_output.h"
#include "core/util/json_document.h"
#include "core/util/text.h"
#include "core/util/xz.h"

namespace ogsgg {
namespace {

namespace fs = std::filesystem;

std::string stemOf(const std::string& datasetPath) {
  return withoutDatasetExtension(fs::path(datasetPath).filename().string());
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

// Reads one image object; every inconsistency is an error naming the field.
struct ImageReader {
  const Dataset& ds;
  const std::string& file;
  const std::string& namesName;

  static bool integer(simdjson::ondemand::value v, int64_t& out) {
    if (v.get_int64().get(out) == simdjson::SUCCESS) return true;
    double d;
    // Range first: converting a double outside int64's range is undefined behaviour.
    if (v.get_double().get(d) == simdjson::SUCCESS && std::abs(d) < 9.0e18 && d == static_cast<double>(static_cast<int64_t>(d))) {
      out = static_cast<int64_t>(d);
      return true;
    }
    return false;
  }

  Result<SceneGraph> image(simdjson::ondemand::object img, size_t index) const {
    const auto where = [&] { return "[" + std::to_string(index) + "]"; };
    SceneGraph g;
    int64_t w = -1, h = -1;
    bool haveId = false, haveObjs = false;
    struct Rel {
      int64_t si, di, sv = -1, dv = -1;
      std::vector<int64_t> preds;
      bool hasSv = false, hasDv = false;
    };
    std::vector<Rel> rels;
    for (auto field : img) {
      std::string_view key;
      if (field.unescaped_key().get(key) != simdjson::SUCCESS) return fieldError(file, where(), "has a malformed key");
      simdjson::ondemand::value v = field.value();
      if (key == "id") {
        int64_t n;
        std::string_view text;
        if (v.get_int64().get(n) == simdjson::SUCCESS) g.id = std::to_string(n);
        else if (v.get_string().get(text) == simdjson::SUCCESS) g.id = std::string(text);
        else return fieldError(file, where() + ".id", "missing or not an integer or string");
        haveId = true;
      } else if (key == "w") {
        if (!integer(v, w)) return fieldError(file, where() + ".w", "missing or not an integer");
      } else if (key == "h") {
        if (!integer(v, h)) return fieldError(file, where() + ".h", "missing or not an integer");
      } else if (key == "objs") {
        simdjson::ondemand::array objs;
        if (v.get_array().get(objs) != simdjson::SUCCESS) return fieldError(file, where() + ".objs", "missing list");
        haveObjs = true;
        size_t k = 0;
        for (auto ov : objs) {
          const auto ow = [&] { return where() + ".objs[" + std::to_string(k) + "]"; };
          simdjson::ondemand::object o;
          if (ov.get_object().get(o) != simdjson::SUCCESS) return fieldError(file, ow(), "is not an object");
          int64_t cls = -1;
          bool haveClass = false;
          double c[4];
          int n = -1;
          std::optional<float> score;
          for (auto of : o) {
            std::string_view ok;
            if (of.unescaped_key().get(ok) != simdjson::SUCCESS) return fieldError(file, ow(), "has a malformed key");
            if (ok == "v") {
              if (!integer(of.value(), cls)) return fieldError(file, ow() + ".v", "missing or not an integer");
              haveClass = true;
            } else if (ok == "score") {
              double d;
              if (of.value().get_double().get(d) != simdjson::SUCCESS || !(d >= 0 && d <= 1))
                return fieldError(file, ow() + ".score", "must be a number from 0 to 1");
              score = static_cast<float>(d);
            } else if (ok == "bb") {
              simdjson::ondemand::array bb;
              if (of.value().get_array().get(bb) != simdjson::SUCCESS) return fieldError(file, ow() + ".bb", "must be [x, y, w, h]");
              n = 0;
              for (auto cv : bb) {
                if (n == 4) return fieldError(file, ow() + ".bb", "must be [x, y, w, h]");
                if (cv.get_double().get(c[n]) != simdjson::SUCCESS) return fieldError(file, ow() + ".bb", "must hold four numbers");
                ++n;
              }
            }
          }
          if (!haveClass) return fieldError(file, ow() + ".v", "missing or not an integer");
          if (cls < 0 || cls >= ds.classes.size()) {
            return fieldError(file, ow() + ".v",
                              "class id " + std::to_string(cls) + " is outside the " + std::to_string(ds.classes.size()) + " classes of " + namesName);
          }
          if (n != 4) return fieldError(file, ow() + ".bb", "must be [x, y, w, h]");
          const Box box{c[0], c[1], c[2], c[3]};
          if (const std::string why = boxProblem(box); !why.empty()) return fieldError(file, ow() + ".bb", why);
          g.objects.push_back({static_cast<int>(cls), box, score});
          ++k;
        }
      } else if (key == "rels") {
        simdjson::ondemand::array list;
        if (v.get_array().get(list) != simdjson::SUCCESS) return fieldError(file, where() + ".rels", "is not a list");
        for (auto rv : list) {
          const auto rw = [&] { return where() + ".rels[" + std::to_string(rels.size()) + "]"; };
          simdjson::ondemand::object r;
          if (rv.get_object().get(r) != simdjson::SUCCESS) return fieldError(file, rw(), "is not an object");
          Rel rel{-1, -1};
          bool haveSi = false, haveDi = false, haveV = false;
          for (auto rf : r) {
            std::string_view rk;
            if (rf.unescaped_key().get(rk) != simdjson::SUCCESS) return fieldError(file, rw(), "has a malformed key");
            if (rk == "si") haveSi = integer(rf.value(), rel.si);
            else if (rk == "di") haveDi = integer(rf.value(), rel.di);
            else if (rk == "sv") {
              rel.hasSv = true;
              if (!integer(rf.value(), rel.sv)) rel.sv = -2;  // not a class id: reported as a mismatch
            } else if (rk == "dv") {
              rel.hasDv = true;
              if (!integer(rf.value(), rel.dv)) rel.dv = -2;
            }
            else if (rk == "v") {
              simdjson::ondemand::array preds;
              if (rf.value().get_array().get(preds) != simdjson::SUCCESS) return fieldError(file, rw() + ".v", "missing list of predicates");
              haveV = true;
              for (auto pv : preds) {
                int64_t p;
                if (!integer(pv.value(), p)) p = -1;
                rel.preds.push_back(p);
              }
            }
          }
          if (!haveSi) return fieldError(file, rw() + ".si", "missing or not an integer");
          if (!haveDi) return fieldError(file, rw() + ".di", "missing or not an integer");
          if (!haveV) return fieldError(file, rw() + ".v", "missing list of predicates");
          rels.push_back(std::move(rel));
        }
      } else if (key == "annotator" || key == "annotated") {
        std::string_view text;
        if (v.get_string().get(text) != simdjson::SUCCESS) return fieldError(file, where() + "." + std::string(key), "is not a string");
        if (text.size() > 1000) return fieldError(file, where() + "." + std::string(key), "is longer than 1,000 bytes");
        (key == "annotator" ? g.provenance.annotator : g.provenance.time) = std::string(text);
      } else if (key == "tags") {
        simdjson::ondemand::object tags;
        if (v.get_object().get(tags) != simdjson::SUCCESS) continue;
        for (auto tf : tags) {
          std::string_view tk, tv;
          if (tf.unescaped_key().get(tk) == simdjson::SUCCESS && tf.value().get_string().get(tv) == simdjson::SUCCESS)
            g.tags.emplace(std::string(tk), std::string(tv));
        }
      }
    }
    if (!haveId) return fieldError(file, where() + ".id", "missing or not an integer or string");
    if (w < 0) return fieldError(file, where() + ".w", "missing or not an integer");
    if (h < 0) return fieldError(file, where() + ".h", "missing or not an integer");
    if (w == 0 || h == 0) return fieldError(file, where(), "image size must be positive");
    if (w > kMaxImageSide) return fieldError(file, where() + ".w", "image width " + std::to_string(w) + " is larger than 1,000,000 pixels");
    if (h > kMaxImageSide) return fieldError(file, where() + ".h", "image height " + std::to_string(h) + " is larger than 1,000,000 pixels");
    if (!haveObjs) return fieldError(file, where() + ".objs", "missing list");
    g.width = static_cast<int>(w);
    g.height = static_cast<int>(h);
    const int64_t n = static_cast<int64_t>(g.objects.size());
    g.triplets.reserve(rels.size());
    for (size_t k = 0; k < rels.size(); ++k) {
      const Rel& rel = rels[k];
      const std::string rw = where() + ".rels[" + std::to_string(k) + "]";
      if (rel.si < 0 || rel.si >= n || rel.di < 0 || rel.di >= n)
        return fieldError(file, rw, "object index out of range (the image has " + std::to_string(n) + " objects)");
      if (rel.hasSv && rel.sv != g.objects[static_cast<size_t>(rel.si)].cls)
        return fieldError(file, rw + ".sv", "does not match the class of object " + std::to_string(rel.si));
      if (rel.hasDv && rel.dv != g.objects[static_cast<size_t>(rel.di)].cls)
        return fieldError(file, rw + ".dv", "does not match the class of object " + std::to_string(rel.di));
      for (int64_t p : rel.preds) {
        if (p < 0 || p >= ds.predicates.size())
          return fieldError(file, rw + ".v", "predicate id outside the " + std::to_string(ds.predicates.size()) + " predicates of " + namesName);
        g.addTriplet({static_cast<int>(rel.si), static_cast<int>(p), static_cast<int>(rel.di)});
      }
    }
    return g;
  }
};

}  // namespace

std::string withoutDatasetExtension(const std::string& path) {
  std::string out = path;
  for (const char* ext : {".xz", ".json"})
    if (out.size() > std::strlen(ext) && out.ends_with(ext)) out.resize(out.size() - std::strlen(ext));
  return out;
}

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
  auto parsedNames = parseJsonDocument(namesText, namesName);
  if (!parsedNames) return parsedNames.error();
  const nlohmann::json& names = *parsedNames;
  if (!names.is_object()) return makeFileError(namesName, "must hold a JSON object {objs, attrs, rels}");
  Dataset ds;
  auto classes = readNames(names, namesName, "objs");
  if (!classes) return classes.error();
  auto predicates = readNames(names, namesName, "rels");
  if (!predicates) return predicates.error();
  ds.classes = std::move(classes).value();
  ds.predicates = std::move(predicates).value();

  // simdjson on-demand: the images are walked once, field by field, in any field order. The text is
  // used in place when it has simdjson's padding spare (readOgsggJson makes sure), else copied.
  thread_local simdjson::ondemand::parser parser;
  std::optional<simdjson::padded_string> copy;
  simdjson::padded_string_view view;
  if (datasetText.capacity() - datasetText.size() >= simdjson::SIMDJSON_PADDING) {
    view = simdjson::padded_string_view(datasetText.data(), datasetText.size(), datasetText.capacity());
  } else {
    copy.emplace(datasetText);
    view = *copy;
  }
  ImageReader reader{ds, datasetName, namesName};
  auto walk = [&]() -> Status {
    try {
      simdjson::ondemand::document doc = parser.iterate(view);
      simdjson::ondemand::array images;
      if (doc.get_array().get(images) != simdjson::SUCCESS) return makeFileError(datasetName, "must hold a JSON list of images");
      size_t i = 0;
      std::unordered_map<std::string, size_t> seenIds;
      for (auto imageValue : images) {
        simdjson::ondemand::object img;
        if (imageValue.get_object().get(img) != simdjson::SUCCESS) return fieldError(datasetName, "[" + std::to_string(i) + "]", "is not an object");
        auto g = reader.image(img, i++);
        if (!g) return g.error();
        // Ids key scores, exports and the studio's list: two images must never share one.
        if (auto [at, fresh] = seenIds.emplace(g->id, i - 1); !fresh)
          return fieldError(datasetName, "[" + std::to_string(i - 1) + "].id",
                            "repeats the id " + printable(g->id, 80) + " of image [" + std::to_string(at->second) + "]; ids must be unique");
        ds.images.push_back(std::move(g).value());
      }
      // Past the list, the document must be over: current_location() only succeeds while tokens remain.
      const char* rest = nullptr;
      if (doc.current_location().get(rest) == simdjson::SUCCESS)
        return makeFileError(datasetName, "has data after the end of its JSON list of images");
      return okStatus();
    } catch (const simdjson::simdjson_error& e) {
      return makeFileError(datasetName, std::string("has a value of the wrong type near image ") + std::to_string(ds.images.size()) + ": " + e.what());
    }
  };
  if (auto s = walk(); !s) {
    // On-demand parsing meets syntax errors lazily: tell a malformed file from a wrong value.
    if (!nlohmann::json::accept(datasetText)) return jsonSyntaxError(datasetText, datasetName);
    return s.error();
  }
  return ds;
}

Result<Dataset> readOgsggJson(const std::string& datasetPath, const std::string& namesPath) {
  auto names = readJsonText(namesPath);
  if (!names) return names.error();
  auto data = readJsonText(datasetPath);
  if (!data) return data.error();
  return parseOgsggJson(*data, *names, datasetPath, namesPath);
}

namespace {

// One image's JSON object, appended to out.
void appendImage(std::string& out, const SceneGraph& g) {
  out += "{\"id\":";
  long long numeric = 0;
  auto [end, ec] = std::from_chars(g.id.data(), g.id.data() + g.id.size(), numeric);
  // A number only when it reads back as the same id ("7"); "07", "-0" stay strings, or they would come back as 7 and 0.
  if (!g.id.empty() && ec == std::errc() && end == g.id.data() + g.id.size() && std::to_string(numeric) == g.id) appendInt(out, numeric);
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
    out += ']';
    if (o.score) {  // shortest text that reads back as the same float
      char buf[24];
      const auto written = std::to_chars(buf, buf + sizeof buf, *o.score);
      out += ",\"score\":";
      out.append(buf, written.ptr);
    }
    out += '}';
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
  if (!g.tags.empty()) out += ",\"tags\":" + nlohmann::json(g.tags).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (!g.provenance.annotator.empty())
    out += ",\"annotator\":" + nlohmann::json(g.provenance.annotator).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (!g.provenance.time.empty()) out += ",\"annotated\":" + nlohmann::json(g.provenance.time).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  out += "}";
}

}  // namespace

std::string writeOgsggJsonImages(const Dataset& dataset) {
  std::string out = "[";
  out.reserve(dataset.images.size() * 400);
  for (size_t i = 0; i < dataset.images.size(); ++i) {
    out += i ? ",\n" : "\n";
    appendImage(out, dataset.images[i]);
  }
  out += "\n]\n";
  return out;
}

void writeOgsggJsonImages(const Dataset& dataset, BufferedOutput& out) {
  std::string piece = "[";
  for (size_t i = 0; i < dataset.images.size(); ++i) {
    piece += i ? ",\n" : "\n";
    appendImage(piece, dataset.images[i]);
    out.write(piece);
    piece.clear();
  }
  piece += "\n]\n";
  out.write(piece);
}

std::string writeOgsggJsonNames(const Dataset& dataset) {
  nlohmann::json names{{"objs", dataset.classes.names()}, {"attrs", nlohmann::json::array()}, {"rels", dataset.predicates.names()}};
  // Readers refuse names that are not UTF-8; should one slip through, it is written with U+FFFD, never thrown.
  return names.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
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
  if (datasetPath.ends_with(".xz")) return save(datasetPath, writeOgsggJsonImages(dataset));
  // Plain JSON streams image by image: the text of a big dataset is never held whole.
  auto out = BufferedOutput::toFile(datasetPath);
  if (!out) return out.error();
  writeOgsggJsonImages(dataset, **out);
  return (*out)->finish();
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
