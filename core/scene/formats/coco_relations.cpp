#include "core/scene/formats/coco_relations.h"

#include <cmath>
#include <filesystem>
#include <unordered_map>

#include <simdjson.h>

#include "core/scene/formats/json_support.h"
#include "core/util/buffered_output.h"

namespace ogsgg {
namespace {

using simdjson::dom::array;
using simdjson::dom::element;
using simdjson::dom::object;

// Reads the arrays of one COCO object; every inconsistency is an error naming the file and the field.
class CocoReader {
 public:
  explicit CocoReader(const std::string& file) : m_file(file) {}

  Result<Dataset> read(element root) {
    object top;
    if (root.get_object().get(top)) return makeFileError(m_file, "is not a COCO object (it should start with {)");
    Dataset ds;
    // Categories first, whatever their place in the file: boxes and relations name them by id.
    if (auto s = categories(top, "categories", ds.classes, m_classOf, true); !s) return s.error();
    if (auto s = categories(top, "rel_categories", ds.predicates, m_predicateOf, false); !s) return s.error();
    if (auto s = images(top, ds); !s) return s.error();
    if (auto s = annotations(top, ds); !s) return s.error();
    if (auto s = relations(top, ds); !s) return s.error();
    return ds;
  }

 private:
  Error error(const std::string& field, const std::string& message) const { return fieldError(m_file, field, message); }


  Status categories(object top, const char* key, Vocabulary& names, std::unordered_map<int64_t, int>& byId, bool required) {
    array list;
    element e;
    if (top[key].get(e)) {
      if (required) return error(key, "missing: a COCO file lists its categories");
      return okStatus();
    }
    if (e.get_array().get(list)) return error(key, "is not a list");
    size_t i = 0;
    for (element c : list) {
      const std::string field = std::string(key) + "[" + std::to_string(i++) + "]";
      int64_t id;
      std::string_view name;
      element v;
      if (c["id"].get(v) || !jsonInteger(v, id)) return error(field + ".id", "missing or not an integer");
      if (c["name"].get(v) || v.get_string().get(name)) return error(field + ".name", "missing or not a string");
      if (byId.count(id)) return error(field + ".id", "repeats the id " + std::to_string(id));
      if (names.find(std::string(name))) return error(field + ".name", "repeats the name \"" + std::string(name) + "\"");
      byId[id] = names.add(std::string(name));
    }
    return okStatus();
  }

  Status images(object top, Dataset& ds) {
    element e;
    array list;
    if (top["images"].get(e)) return error("images", "missing: a COCO file lists its images");
    if (e.get_array().get(list)) return error("images", "is not a list");
    size_t i = 0;
    for (element img : list) {
      const std::string field = "images[" + std::to_string(i++) + "]";
      int64_t id, w = 0, h = 0;
      element v;
      if (img["id"].get(v) || !jsonInteger(v, id)) return error(field + ".id", "missing or not an integer");
      if (m_imageOf.count(id)) return error(field + ".id", "repeats the image id " + std::to_string(id));
      if (!img["width"].get(v) && (!jsonInteger(v, w) || w < 0 || w > kMaxImageSide))
        return error(field + ".width", "is not a whole number of pixels from 0 to 1,000,000");
      if (!img["height"].get(v) && (!jsonInteger(v, h) || h < 0 || h > kMaxImageSide))
        return error(field + ".height", "is not a whole number of pixels from 0 to 1,000,000");
      SceneGraph g;
      std::string_view fileName;
      if (!img["file_name"].get(v)) {
        if (v.get_string().get(fileName)) return error(field + ".file_name", "is not a string");
        g.id = std::filesystem::path(std::string(fileName)).stem().string();
      }
      if (g.id.empty()) g.id = std::to_string(id);
      g.width = static_cast<int>(w);
      g.height = static_cast<int>(h);
      readJsonTags(img, g.tags);
      m_imageOf[id] = ds.images.size();
      ds.images.push_back(std::move(g));
    }
    return okStatus();
  }

  Status annotations(object top, Dataset& ds) {
    element e;
    array list;
    if (top["annotations"].get(e)) return okStatus();  // images without boxes
    if (e.get_array().get(list)) return error("annotations", "is not a list");
    size_t i = 0;
    for (element a : list) {
      const std::string field = "annotations[" + std::to_string(i++) + "]";
      int64_t id, imageId, category;
      element v;
      if (a["id"].get(v) || !jsonInteger(v, id)) return error(field + ".id", "missing or not an integer");
      if (a["image_id"].get(v) || !jsonInteger(v, imageId)) return error(field + ".image_id", "missing or not an integer");
      if (a["category_id"].get(v) || !jsonInteger(v, category)) return error(field + ".category_id", "missing or not an integer");
      auto img = m_imageOf.find(imageId);
      if (img == m_imageOf.end()) return error(field + ".image_id", "names no image of \"images\" (" + std::to_string(imageId) + ")");
      auto cls = m_classOf.find(category);
      if (cls == m_classOf.end()) return error(field + ".category_id", "names no category of \"categories\" (" + std::to_string(category) + ")");
      if (m_boxOf.count(id)) return error(field + ".id", "repeats the annotation id " + std::to_string(id));
      array bbox;
      if (a["bbox"].get(v) || v.get_array().get(bbox) || bbox.size() != 4) return error(field + ".bbox", "missing or not a list of four numbers [x, y, w, h]");
      double b[4];
      size_t k = 0;
      for (element n : bbox)
        if (n.get_double().get(b[k++])) return error(field + ".bbox", "holds something that is not a number");
      const Box box{b[0], b[1], b[2], b[3]};
      if (const std::string why = boxProblem(box); !why.empty()) return error(field + ".bbox", why);
      SceneObject o{cls->second, box, std::nullopt};
      double score;
      if (!a["score"].get(v)) {
        if (v.get_double().get(score) || !(score >= 0 && score <= 1)) return error(field + ".score", "is not a number from 0 to 1");
        o.score = static_cast<float>(score);
      }
      SceneGraph& g = ds.images[img->second];
      m_boxOf[id] = {img->second, static_cast<int>(g.objects.size())};
      g.objects.push_back(o);
    }
    return okStatus();
  }

  Status relations(object top, Dataset& ds) {
    element e;
    array list;
    if (top["rel_annotations"].get(e)) return okStatus();
    if (e.get_array().get(list)) return error("rel_annotations", "is not a list");
    size_t i = 0;
    for (element r : list) {
      const std::string field = "rel_annotations[" + std::to_string(i++) + "]";
      int64_t s, p, o, imageId;
      element v;
      if (r["subject_id"].get(v) || !jsonInteger(v, s)) return error(field + ".subject_id", "missing or not an integer");
      if (r["object_id"].get(v) || !jsonInteger(v, o)) return error(field + ".object_id", "missing or not an integer");
      if (r["predicate_id"].get(v) || !jsonInteger(v, p)) return error(field + ".predicate_id", "missing or not an integer");
      auto sb = m_boxOf.find(s), ob = m_boxOf.find(o);
      if (sb == m_boxOf.end()) return error(field + ".subject_id", "names no box of \"annotations\" (" + std::to_string(s) + ")");
      if (ob == m_boxOf.end()) return error(field + ".object_id", "names no box of \"annotations\" (" + std::to_string(o) + ")");
      if (sb->second.first != ob->second.first) return error(field, "relates boxes of two different images");
      if (!r["image_id"].get(v)) {
        auto img = jsonInteger(v, imageId) ? m_imageOf.find(imageId) : m_imageOf.end();
        if (img == m_imageOf.end() || img->second != sb->second.first) return error(field + ".image_id", "is not the image of its boxes");
      }
      auto pred = m_predicateOf.find(p);
      if (pred == m_predicateOf.end()) return error(field + ".predicate_id", "names no category of \"rel_categories\" (" + std::to_string(p) + ")");
      ds.images[sb->second.first].addTriplet({sb->second.second, pred->second, ob->second.second});
    }
    return okStatus();
  }

  const std::string& m_file;
  std::unordered_map<int64_t, int> m_classOf, m_predicateOf;
  std::unordered_map<int64_t, size_t> m_imageOf;
  std::unordered_map<int64_t, std::pair<size_t, int>> m_boxOf;  // annotation id -> (image, object)
};

// A canonical non-negative integer ("12", not "012" or "1e3"): written as the COCO image id itself.
bool canonicalInteger(const std::string& s) {
  if (s.empty() || s.size() > 15 || (s.size() > 1 && s[0] == '0')) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

template <typename Sink>
void writeText(const Dataset& ds, Sink& out) {
  std::vector<long long> ids(ds.images.size());
  bool numeric = true;
  std::unordered_map<std::string, int> seen;
  for (const SceneGraph& g : ds.images) numeric = numeric && canonicalInteger(g.id) && ++seen[g.id] == 1;
  for (size_t i = 0; i < ds.images.size(); ++i) ids[i] = numeric ? std::stoll(ds.images[i].id) : static_cast<long long>(i) + 1;
  std::string s;
  auto flush = [&] {
    out.write(s);
    s.clear();
  };
  auto vocabulary = [&](const char* key, const Vocabulary& v, bool super, bool first) {
    s += first ? "{\"" : "],\n \"";
    s += key;
    s += "\": [";
    for (int i = 0; i < v.size(); ++i) {
      s += i ? ",\n  {\"id\": " : "\n  {\"id\": ";
      appendInt(s, i);
      s += ", \"name\": ";
      appendJsonString(s, v.name(i));
      if (super) s += ", \"supercategory\": \"object\"";
      s += "}";
    }
  };
  vocabulary("categories", ds.classes, true, true);
  vocabulary("rel_categories", ds.predicates, false, false);
  s += "],\n \"images\": [";
  for (size_t i = 0; i < ds.images.size(); ++i) {
    const SceneGraph& g = ds.images[i];
    s += i ? ",\n  {\"id\": " : "\n  {\"id\": ";
    appendInt(s, ids[i]);
    s += ", \"file_name\": ";
    appendJsonString(s, g.id + ".jpg");
    s += ", \"width\": ";
    appendInt(s, g.width);
    s += ", \"height\": ";
    appendInt(s, g.height);
    appendJsonTags(s, g.tags);
    s += "}";
    if (s.size() > (1 << 16)) flush();
  }
  s += "],\n \"annotations\": [";
  long long box = 0;
  for (size_t i = 0; i < ds.images.size(); ++i)
    for (const SceneObject& o : ds.images[i].objects) {
      s += box ? ",\n  {\"id\": " : "\n  {\"id\": ";
      appendInt(s, box++);
      s += ", \"image_id\": ";
      appendInt(s, ids[i]);
      s += ", \"category_id\": ";
      appendInt(s, o.cls);
      s += ", \"bbox\": [";
      appendNumber(s, o.box.x);
      s += ", ";
      appendNumber(s, o.box.y);
      s += ", ";
      appendNumber(s, o.box.w);
      s += ", ";
      appendNumber(s, o.box.h);
      s += "], \"area\": ";
      appendNumber(s, o.box.w * o.box.h);
      s += ", \"iscrowd\": 0";
      if (o.score) {
        s += ", \"score\": ";
        appendNumber(s, *o.score);
      }
      s += "}";
      if (s.size() > (1 << 16)) flush();
    }
  s += "],\n \"rel_annotations\": [";
  long long first = 0, rel = 0;  // the image's first box id
  for (size_t i = 0; i < ds.images.size(); ++i) {
    for (const Triplet& t : ds.images[i].triplets) {
      s += rel ? ",\n  {\"id\": " : "\n  {\"id\": ";
      appendInt(s, rel++);
      s += ", \"subject_id\": ";
      appendInt(s, first + t.s);
      s += ", \"predicate_id\": ";
      appendInt(s, t.p);
      s += ", \"object_id\": ";
      appendInt(s, first + t.o);
      s += ", \"image_id\": ";
      appendInt(s, ids[i]);
      s += "}";
      if (s.size() > (1 << 16)) flush();
    }
    first += static_cast<long long>(ds.images[i].objects.size());
  }
  s += "]}\n";
  flush();
}


}  // namespace

Result<Dataset> parseCocoRelations(const std::string& text, const std::string& name) {
  simdjson::dom::parser parser;
  element root;
  if (auto s = parseJsonDom(parser, text, name, root); !s) return s.error();
  return CocoReader(name).read(root);
}

Result<Dataset> readCocoRelations(const std::string& path) {
  auto text = readJsonText(path);
  if (!text) return text.error();
  return parseCocoRelations(*text, path);
}

Status writeCocoRelations(const Dataset& dataset, const std::string& path) {
  auto out = BufferedOutput::toFile(path);
  if (!out) return out.error();
  writeText(dataset, **out);
  return (*out)->finish();
}

std::string cocoRelationsText(const Dataset& dataset) {
  std::string text;
  JsonTextSink sink{text};
  writeText(dataset, sink);
  return text;
}

bool looksLikeCocoRelations(const std::string& path) {
  if (!path.ends_with(".json")) return false;
  const std::string head = jsonHead(path);
  if (firstJsonChar(head) != '{') return false;
  if (hasJsonKey(head, "rel_categories") || hasJsonKey(head, "rel_annotations")) return true;
  // COCO's own order puts "categories" last, after the boxes: "images" or "annotations" near the start will do,
  // unless it is OpenPSG's (its images are under "data", its classes "thing_classes").
  if (hasJsonKey(head, "thing_classes") || hasJsonKey(head, "predicate_classes")) return false;
  return hasJsonKey(head, "images") || hasJsonKey(head, "annotations") || hasJsonKey(head, "categories");
}

}  // namespace ogsgg
