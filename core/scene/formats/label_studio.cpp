#include "core/scene/formats/label_studio.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <unordered_map>
#include <unordered_set>

#include <simdjson.h>

#include "core/scene/formats/json_support.h"
#include "core/scene/formats/ogsgg_json.h"
#include "core/util/atomic_file.h"
#include "core/util/text.h"

namespace ogsgg {
namespace {

using simdjson::dom::array;
using simdjson::dom::element;
using simdjson::dom::object;


// "/data/upload/3/2b3c4d5e-0007.jpg" -> "0007"; "images/0007.png" -> "0007"; "s3://b/x.jpg?X=1" -> "x".
std::string imageIdOf(std::string path) {
  if (auto q = path.find('?'); q != std::string::npos) {
    // Label Studio's local files: "/data/local-files/?d=images/0007.jpg"
    const std::string query = path.substr(q + 1);
    path = query.starts_with("d=") ? query.substr(2) : path.substr(0, q);
  }
  std::string stem = std::filesystem::path(path).stem().string();
  const bool upload = path.find("/upload/") != std::string::npos;
  if (upload && stem.size() > 9 && stem[8] == '-' &&
      std::all_of(stem.begin(), stem.begin() + 8, [](char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; }))
    stem = stem.substr(9);
  return stem;
}

class LabelStudioReader {
 public:
  LabelStudioReader(const std::string& file, Vocabulary classes, Vocabulary predicates)
      : m_file(file), m_classes(std::move(classes)), m_predicates(std::move(predicates)) {}

  Result<std::vector<AnnotatorDataset>> read(element root) {
    array tasks;
    if (root.get_array().get(tasks)) return makeFileError(m_file, "is not a Label Studio export (a list of tasks)");
    size_t t = 0;
    for (element task : tasks) {
      const std::string field = "[" + std::to_string(t++) + "]";
      element v;
      std::string_view image;
      if (task["data"]["image"].get(v) || v.get_string().get(image)) return error(field + ".data.image", "missing or not a string");
      array annotations;
      if (task["annotations"].get(v)) continue;  // a task nobody annotated
      if (v.get_array().get(annotations)) return error(field + ".annotations", "is not a list");
      size_t a = 0;
      for (element ann : annotations) {
        const std::string af = field + ".annotations[" + std::to_string(a++) + "]";
        bool cancelled = false;
        if (!ann["was_cancelled"].get(v) && !v.get_bool().get(cancelled) && cancelled) continue;  // skipped by its annotator
        auto who = annotatorOf(ann, af);
        if (!who) return who.error();
        auto g = scene(ann, af, imageIdOf(std::string(image)));
        if (!g) return g.error();
        // Who and when, as the export says: the time of the annotation's last update (else its creation); the
        // annotator as this program wrote it, else (in an export of Label Studio's own, which has the times)
        // completed_by. An export this program wrote without provenance comes back without.
        element when;
        std::string_view time, name;
        if ((!ann["updated_at"].get(when) && !when.get_string().get(time)) || (!ann["created_at"].get(when) && !when.get_string().get(time)))
          g->provenance.time = std::string(time.substr(0, 100));
        if (!ann["ogsgg_annotator"].get(when) && !when.get_string().get(name)) g->provenance.annotator = std::string(name.substr(0, 1000));
        else if (!g->provenance.time.empty()) g->provenance.annotator = *who;
        datasetOf(*who).images.push_back(std::move(g).value());
      }
    }
    for (AnnotatorDataset& d : m_out) {
      d.dataset.classes = m_classes;
      d.dataset.predicates = m_predicates;
    }
    return std::move(m_out);
  }

 private:
  Error error(const std::string& field, const std::string& message) const { return fieldError(m_file, field, message); }

  Result<std::string> annotatorOf(element ann, const std::string& field) const {
    element v;
    if (ann["completed_by"].get(v)) return std::string("unknown");
    int64_t id;
    if (jsonInteger(v, id)) return std::to_string(id);
    std::string_view text;
    const auto named = [&](std::string_view t) -> Result<std::string> {
      if (t.size() > 1000) return error(field + ".completed_by", "is longer than 1,000 bytes");
      return std::string(t);
    };
    if (!v.get_string().get(text)) return named(text);
    if (!v["email"].get_string().get(text)) return named(text);
    if (!v["id"].get(v) && jsonInteger(v, id)) return std::to_string(id);
    return error(field + ".completed_by", "is neither a user id nor a user with an email");
  }

  Dataset& datasetOf(const std::string& annotator) {
    for (AnnotatorDataset& d : m_out)
      if (d.annotator == annotator) return d.dataset;
    m_out.push_back({annotator, {}});
    return m_out.back().dataset;
  }

  Result<SceneGraph> scene(element ann, const std::string& field, const std::string& id) {
    SceneGraph g;
    g.id = id;
    element v;
    array results;
    if (ann["result"].get(v) || v.get_array().get(results)) return error(field + ".result", "missing or not a list");
    std::unordered_map<std::string, int> region;  // result id -> object
    struct Relation {
      std::string from, to, direction, label, field;
    };
    std::vector<Relation> relations;
    // A per-region attribute (choices, text, rating ... with perRegion in the labelling config) is a result of its
    // own that shares its rectangle's id: not part of a scene graph, passed over.
    std::unordered_set<std::string> rectangles;
    for (element res : results) {
      std::string_view type, rid;
      if (!res["type"].get(v) && !v.get_string().get(type) && type == "rectanglelabels" && !res["id"].get(v) && !v.get_string().get(rid))
        rectangles.insert(std::string(rid));
    }
    size_t r = 0;
    for (element res : results) {
      const std::string rf = field + ".result[" + std::to_string(r++) + "]";
      std::string_view type;
      if (res["type"].get(v) || v.get_string().get(type)) return error(rf + ".type", "missing or not a string");
      if (type == "relation") {
        Relation rel;
        std::string_view s;
        if (res["from_id"].get(v) || v.get_string().get(s)) return error(rf + ".from_id", "missing or not a string");
        rel.from = std::string(s);
        if (res["to_id"].get(v) || v.get_string().get(s)) return error(rf + ".to_id", "missing or not a string");
        rel.to = std::string(s);
        rel.direction = "right";
        if (!res["direction"].get(v)) {
          if (v.get_string().get(s) || (s != "right" && s != "left" && s != "bi")) return error(rf + ".direction", "is not right, left or bi");
          rel.direction = std::string(s);
        }
        array labels;
        if (res["labels"].get(v) || v.get_array().get(labels) || labels.size() != 1 || labels.at(0).get_string().get(s))
          return error(rf + ".labels", "a relation needs exactly one label (its predicate)");
        rel.label = std::string(s);
        rel.field = rf;
        relations.push_back(std::move(rel));
        continue;
      }
      if (type != "rectanglelabels") {
        std::string_view rid;
        if (!res["id"].get(v) && !v.get_string().get(rid) && rectangles.count(std::string(rid))) continue;
        return error(rf + ".type", "\"" + printable(std::string(type), 40) + "\" regions are not read (rectangles and relations are; per-region attributes that share a rectangle's id are passed over)");
      }
      std::string_view rid;
      if (res["id"].get(v) || v.get_string().get(rid)) return error(rf + ".id", "missing or not a string");
      int64_t w, h;
      if (res["original_width"].get(v) || !jsonInteger(v, w) || w <= 0 || w > kMaxImageSide)
        return error(rf + ".original_width", "missing or not a whole number of pixels from 1 to 1,000,000");
      if (res["original_height"].get(v) || !jsonInteger(v, h) || h <= 0 || h > kMaxImageSide)
        return error(rf + ".original_height", "missing or not a whole number of pixels from 1 to 1,000,000");
      if ((g.width && g.width != w) || (g.height && g.height != h)) return error(rf, "gives another image size than the task's other regions");
      g.width = static_cast<int>(w);
      g.height = static_cast<int>(h);
      object value;
      if (res["value"].get(v) || v.get_object().get(value)) return error(rf + ".value", "missing or not an object");
      double p[4];
      const char* keys[] = {"x", "y", "width", "height"};
      for (int k = 0; k < 4; ++k)
        if (value[keys[k]].get(v) || v.get_double().get(p[k])) return error(rf + ".value." + keys[k], "missing or not a number");
      double rotation = 0;
      if (!value["rotation"].get(v) && (v.get_double().get(rotation) || rotation != 0))
        return error(rf + ".value.rotation", "a rotated rectangle is not read (only axis-aligned boxes)");
      array labels;
      std::string_view label;
      if (value["rectanglelabels"].get(v) || v.get_array().get(labels) || labels.size() != 1 || labels.at(0).get_string().get(label))
        return error(rf + ".value.rectanglelabels", "a rectangle needs exactly one label (its class)");
      // Percent back to pixels. Through percent a value comes back a few ulps off; one that close to a value of at
      // most 6 decimals (a whole, half, quarter pixel ...) is that value, so a box written here comes back as it was.
      const auto pixels = [](double percent, int side) {
        const double px = percent * static_cast<double>(side) / 100.0, decimal = std::round(px * 1e6) / 1e6;
        return std::abs(px - decimal) <= 1e-12 * std::max(1.0, std::abs(px)) ? decimal : px;
      };
      const Box box{pixels(p[0], w), pixels(p[1], h), pixels(p[2], w), pixels(p[3], h)};
      if (const std::string why = boxProblem(box); !why.empty()) return error(rf + ".value", why);
      if (region.count(std::string(rid))) return error(rf + ".id", "repeats the region id \"" + printable(std::string(rid), 40) + "\"");
      region[std::string(rid)] = static_cast<int>(g.objects.size());
      const std::string cls(label);
      const auto known = m_classes.find(cls);
      g.objects.push_back({known ? *known : m_classes.add(cls), box, std::nullopt});
    }
    for (const Relation& rel : relations) {
      auto from = region.find(rel.from), to = region.find(rel.to);
      if (from == region.end()) return error(rel.field + ".from_id", "names no rectangle of this annotation");
      if (to == region.end()) return error(rel.field + ".to_id", "names no rectangle of this annotation");
      const auto known = m_predicates.find(rel.label);
      const int p = known ? *known : m_predicates.add(rel.label);
      if (rel.direction != "left") g.addTriplet({from->second, p, to->second});
      if (rel.direction != "right") g.addTriplet({to->second, p, from->second});
    }
    return g;
  }

  const std::string& m_file;
  Vocabulary m_classes, m_predicates;
  std::vector<AnnotatorDataset> m_out;
};

std::string xmlUnescape(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') {
      out += s[i];
      continue;
    }
    static const std::pair<const char*, char> entities[] = {{"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
    bool done = false;
    for (const auto& [name, c] : entities)
      if (s.compare(i, std::strlen(name), name) == 0) {
        out += c;
        i += std::strlen(name) - 1;
        done = true;
        break;
      }
    if (!done) out += '&';
  }
  return out;
}

// The values of every <Tag value="..."> of a labelling config, in order.
std::vector<std::string> configValues(const std::string& xml, const std::string& tag) {
  std::vector<std::string> out;
  const std::string open = "<" + tag + " ";
  for (size_t at = xml.find(open); at != std::string::npos; at = xml.find(open, at + 1)) {
    const size_t end = xml.find('>', at);
    const size_t v = xml.find("value=\"", at);
    if (v == std::string::npos || v > end) continue;
    const size_t close = xml.find('"', v + 7);
    if (close == std::string::npos || close > end) continue;
    out.push_back(xmlUnescape(xml.substr(v + 7, close - v - 7)));
  }
  return out;
}

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

Result<std::vector<AnnotatorDataset>> parseLabelStudio(const std::string& text, const std::string& name, const std::string& config) {
  simdjson::dom::parser parser;
  element root;
  if (auto s = parseJsonDom(parser, text, name, root); !s) return s.error();
  // The config's labels first, in its order (what a round trip keeps); labels only the export uses follow.
  Vocabulary classes, predicates;
  for (const std::string& c : configValues(config, "Label"))
    if (!classes.find(c)) classes.add(c);
  for (const std::string& p : configValues(config, "Relation"))
    if (!predicates.find(p)) predicates.add(p);
  return LabelStudioReader(name, classes, predicates).read(root);
}

Result<std::vector<AnnotatorDataset>> readLabelStudioAnnotators(const std::string& path) {
  auto text = readJsonText(path);
  if (!text) return text.error();
  std::string config;
  const std::string configPath = labelStudioConfigPath(path);
  if (std::filesystem::exists(configPath) && !readTextFile(configPath, config)) return makeFileError(configPath, readProblem(configPath));
  return parseLabelStudio(*text, path, config);
}

Result<Dataset> readLabelStudio(const std::string& path, const std::string& annotator) {
  auto all = readLabelStudioAnnotators(path);
  if (!all) return all.error();
  std::vector<std::string> names;
  for (AnnotatorDataset& d : *all) {
    if (d.annotator == annotator || (annotator.empty() && all->size() == 1)) return std::move(d.dataset);
    names.push_back(d.annotator);
  }
  if (all->empty()) return makeFileError(path, "holds no annotation");
  if (annotator.empty())
    return makeFileError(path, "holds the annotations of " + std::to_string(names.size()) + " annotators (" + join(names, ", ") +
                                   "): say whose with --annotator (Python: annotator=)");
  return makeFileError(path, "has no annotator \"" + annotator + "\" (" + join(names, ", ") + ")");
}

std::string labelStudioText(const Dataset& ds) {
  std::string s = "[";
  for (size_t i = 0; i < ds.images.size(); ++i) {
    const SceneGraph& g = ds.images[i];
    s += i ? ",\n {\"id\": " : "\n {\"id\": ";
    appendInt(s, static_cast<long long>(i) + 1);
    s += ", \"data\": {\"image\": ";
    appendJsonString(s, g.id + ".jpg");
    s += "}, \"annotations\": [{\"id\": ";
    appendInt(s, static_cast<long long>(i) + 1);
    s += ", \"completed_by\": 1, ";
    // Who and when, kept through Label Studio: the annotator's name in a field of ours, the time in its own.
    if (!g.provenance.annotator.empty()) {
      s += "\"ogsgg_annotator\": ";
      appendJsonString(s, g.provenance.annotator);
      s += ", ";
    }
    if (!g.provenance.time.empty()) {
      s += "\"updated_at\": ";
      appendJsonString(s, g.provenance.time);
      s += ", ";
    }
    s += "\"was_cancelled\": false, \"result\": [";
    const double W = g.width > 0 ? g.width : 1, H = g.height > 0 ? g.height : 1;
    for (size_t k = 0; k < g.objects.size(); ++k) {
      const SceneObject& o = g.objects[k];
      s += k ? ",\n  {\"id\": \"r" : "\n  {\"id\": \"r";
      appendInt(s, static_cast<long long>(k));
      s += "\", \"type\": \"rectanglelabels\", \"from_name\": \"label\", \"to_name\": \"image\", \"original_width\": ";
      appendInt(s, static_cast<long long>(W));
      s += ", \"original_height\": ";
      appendInt(s, static_cast<long long>(H));
      s += ", \"image_rotation\": 0, \"value\": {\"x\": ";
      appendNumber(s, o.box.x / W * 100.0);
      s += ", \"y\": ";
      appendNumber(s, o.box.y / H * 100.0);
      s += ", \"width\": ";
      appendNumber(s, o.box.w / W * 100.0);
      s += ", \"height\": ";
      appendNumber(s, o.box.h / H * 100.0);
      s += ", \"rotation\": 0, \"rectanglelabels\": [";
      appendJsonString(s, ds.classes.name(o.cls));
      s += "]}}";
    }
    for (const Triplet& t : g.triplets) {
      s += g.objects.empty() ? "\n  {" : ",\n  {";
      s += "\"type\": \"relation\", \"from_id\": \"r";
      appendInt(s, t.s);
      s += "\", \"to_id\": \"r";
      appendInt(s, t.o);
      s += "\", \"direction\": \"right\", \"labels\": [";
      appendJsonString(s, ds.predicates.name(t.p));
      s += "]}";
    }
    s += "]}]}";
  }
  s += "]\n";
  return s;
}

std::string labelStudioConfig(const Dataset& ds) {
  std::string x = "<View>\n  <Image name=\"image\" value=\"$image\"/>\n  <RectangleLabels name=\"label\" toName=\"image\">\n";
  for (const std::string& c : ds.classes.names()) x += "    <Label value=\"" + xmlEscape(c) + "\"/>\n";
  x += "  </RectangleLabels>\n  <Relations>\n";
  for (const std::string& p : ds.predicates.names()) x += "    <Relation value=\"" + xmlEscape(p) + "\"/>\n";
  x += "  </Relations>\n</View>\n";
  return x;
}

std::string labelStudioConfigPath(const std::string& path) { return withoutDatasetExtension(path) + "-config.xml"; }

Status writeLabelStudio(const Dataset& dataset, const std::string& path) {
  if (auto s = writeFileAtomic(labelStudioConfigPath(path), labelStudioConfig(dataset)); !s) return s;
  return writeFileAtomic(path, labelStudioText(dataset));
}

bool looksLikeLabelStudio(const std::string& path) {
  if (!path.ends_with(".json")) return false;
  const std::string head = jsonHead(path);
  return firstJsonChar(head) == '[' && hasJsonKey(head, "data") && (hasJsonKey(head, "annotations") || hasJsonKey(head, "predictions")) &&
         !hasJsonKey(head, "objs");
}

}  // namespace ogsgg
