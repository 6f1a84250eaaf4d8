#include "core/scene/formats/psg_json.h"

#include <cmath>
#include <filesystem>
#include <set>

#include <simdjson.h>

#include "core/scene/formats/json_support.h"
#include "core/util/buffered_output.h"

namespace ogsgg {
namespace {

using simdjson::dom::array;
using simdjson::dom::element;
using simdjson::dom::object;


// An image id as PSG writes it: a string ("107900"), or a number.
bool idText(element e, std::string& out) {
  std::string_view s;
  int64_t n;
  if (!e.get_string().get(s)) out = std::string(s);
  else if (jsonInteger(e, n)) out = std::to_string(n);
  else return false;
  return true;
}

class PsgReader {
 public:
  explicit PsgReader(const std::string& file) : m_file(file) {}

  Result<Dataset> read(element root, DatasetSplit split) {
    object top;
    if (root.get_object().get(top)) return makeFileError(m_file, "is not an OpenPSG object (it should start with {)");
    Dataset ds;
    if (auto s = names(top, "thing_classes", ds.classes, true); !s) return s.error();
    if (auto s = names(top, "stuff_classes", ds.classes, false); !s) return s.error();
    if (auto s = names(top, "predicate_classes", ds.predicates, true); !s) return s.error();
    std::set<std::string> test;
    element v;
    array list;
    if (!top["test_image_ids"].get(v)) {
      if (v.get_array().get(list)) return error("test_image_ids", "is not a list");
      size_t i = 0;
      for (element id : list) {
        std::string text;
        if (!idText(id, text)) return error("test_image_ids[" + std::to_string(i) + "]", "is not an image id");
        test.insert(text);
        ++i;
      }
    }
    if (top["data"].get(v)) return error("data", "missing: psg.json lists its images under \"data\"");
    if (v.get_array().get(list)) return error("data", "is not a list");
    size_t i = 0;
    for (element img : list) {
      const std::string field = "data[" + std::to_string(i++) + "]";
      std::string imageId;
      if (img["image_id"].get(v) || !idText(v, imageId)) return error(field + ".image_id", "missing or not an image id");
      const bool isTest = test.count(imageId) > 0;
      auto g = image(img, field, ds, imageId);
      if (!g) return g.error();
      if (split == DatasetSplit::All || (split == DatasetSplit::Test) == isTest) ds.images.push_back(std::move(g).value());
    }
    return ds;
  }

 private:
  Error error(const std::string& field, const std::string& message) const { return fieldError(m_file, field, message); }

  Status names(object top, const char* key, Vocabulary& into, bool required) {
    element v;
    array list;
    if (top[key].get(v)) return required ? Status(error(key, "missing")) : okStatus();
    if (v.get_array().get(list)) return error(key, "is not a list");
    size_t i = 0;
    for (element n : list) {
      std::string_view name;
      const std::string field = std::string(key) + "[" + std::to_string(i++) + "]";
      if (n.get_string().get(name)) return error(field, "is not a string");
      if (into.find(std::string(name))) return error(field, "repeats the name \"" + std::string(name) + "\"");
      into.add(std::string(name));
    }
    return okStatus();
  }

  Result<SceneGraph> image(element img, const std::string& field, const Dataset& ds, const std::string& imageId) {
    SceneGraph g;
    element v;
    int64_t w = 0, h = 0;
    if (!img["width"].get(v) && (!jsonInteger(v, w) || w < 0 || w > kMaxImageSide))
      return error(field + ".width", "is not a whole number of pixels from 0 to 1,000,000");
    if (!img["height"].get(v) && (!jsonInteger(v, h) || h < 0 || h > kMaxImageSide))
      return error(field + ".height", "is not a whole number of pixels from 0 to 1,000,000");
    g.width = static_cast<int>(w);
    g.height = static_cast<int>(h);
    std::string_view fileName;
    if (!img["file_name"].get(v)) {
      if (v.get_string().get(fileName)) return error(field + ".file_name", "is not a string");
      g.id = std::filesystem::path(std::string(fileName)).stem().string();
    }
    if (g.id.empty()) g.id = imageId;
    readJsonTags(img, g.tags);
    array list;
    if (!img["annotations"].get(v)) {
      if (v.get_array().get(list)) return error(field + ".annotations", "is not a list");
      size_t k = 0;
      for (element a : list) {
        const std::string af = field + ".annotations[" + std::to_string(k++) + "]";
        int64_t category, mode = 0;
        if (a["category_id"].get(v) || !jsonInteger(v, category)) return error(af + ".category_id", "missing or not an integer");
        if (category < 0 || category >= ds.classes.size())
          return error(af + ".category_id", "is outside the " + std::to_string(ds.classes.size()) + " thing and stuff classes");
        if (!a["bbox_mode"].get(v) && (!jsonInteger(v, mode) || (mode != 0 && mode != 1)))
          return error(af + ".bbox_mode", "is neither 0 ([x1, y1, x2, y2]) nor 1 ([x, y, w, h])");
        array bbox;
        if (a["bbox"].get(v) || v.get_array().get(bbox) || bbox.size() != 4) return error(af + ".bbox", "missing or not a list of four numbers");
        double b[4];
        size_t n = 0;
        for (element x : bbox)
          if (x.get_double().get(b[n++])) return error(af + ".bbox", "holds something that is not a number");
        const Box box = mode == 0 ? Box{b[0], b[1], b[2] - b[0], b[3] - b[1]} : Box{b[0], b[1], b[2], b[3]};
        if (const std::string why = boxProblem(box); !why.empty()) return error(af + ".bbox", why);
        g.objects.push_back({static_cast<int>(category), box, std::nullopt});
      }
    }
    if (!img["relations"].get(v)) {
      if (v.get_array().get(list)) return error(field + ".relations", "is not a list");
      size_t k = 0;
      const int n = static_cast<int>(g.objects.size());
      for (element r : list) {
        const std::string rf = field + ".relations[" + std::to_string(k++) + "]";
        array triple;
        int64_t x[3];
        size_t m = 0;
        if (r.get_array().get(triple) || triple.size() != 3) return error(rf, "is not a list [subject, object, predicate]");
        for (element e : triple)
          if (!jsonInteger(e, x[m++])) return error(rf, "holds something that is not an integer");
        if (x[0] < 0 || x[0] >= n || x[1] < 0 || x[1] >= n)
          return error(rf, "names an annotation outside the image's " + std::to_string(n) + " annotations");
        if (x[2] < 0 || x[2] >= ds.predicates.size()) return error(rf, "names a predicate outside the " + std::to_string(ds.predicates.size()) + " predicate_classes");
        g.addTriplet({static_cast<int>(x[0]), static_cast<int>(x[2]), static_cast<int>(x[1])});
      }
    }
    return g;
  }

  const std::string& m_file;
};

void appendNames(std::string& s, const Vocabulary& v) {
  s += "[";
  for (int i = 0; i < v.size(); ++i) {
    if (i) s += ", ";
    appendJsonString(s, v.name(i));
  }
  s += "]";
}

}  // namespace

Result<Dataset> parsePsgJson(const std::string& text, const std::string& name, DatasetSplit split) {
  simdjson::dom::parser parser;
  element root;
  if (auto s = parseJsonDom(parser, text, name, root); !s) return s.error();
  return PsgReader(name).read(root, split);
}

Result<Dataset> readPsgJson(const std::string& path, DatasetSplit split) {
  auto text = readJsonText(path);
  if (!text) return text.error();
  return parsePsgJson(*text, path, split);
}

namespace {

template <typename Sink>
void writePsgText(const Dataset& ds, Sink& out) {
  std::string s = "{\"thing_classes\": ";
  appendNames(s, ds.classes);
  s += ",\n \"stuff_classes\": [],\n \"predicate_classes\": ";
  appendNames(s, ds.predicates);
  s += ",\n \"test_image_ids\": [],\n \"data\": [";
  for (size_t i = 0; i < ds.images.size(); ++i) {
    const SceneGraph& g = ds.images[i];
    s += i ? ",\n  {\"file_name\": " : "\n  {\"file_name\": ";
    appendJsonString(s, g.id + ".jpg");
    s += ", \"image_id\": ";
    appendJsonString(s, g.id);
    s += ", \"width\": ";
    appendInt(s, g.width);
    s += ", \"height\": ";
    appendInt(s, g.height);
    appendJsonTags(s, g.tags);
    s += ", \"annotations\": [";
    for (size_t k = 0; k < g.objects.size(); ++k) {
      const SceneObject& o = g.objects[k];
      s += k ? ", {\"bbox\": [" : "{\"bbox\": [";
      appendNumber(s, o.box.x);
      s += ", ";
      appendNumber(s, o.box.y);
      s += ", ";
      appendNumber(s, o.box.x + o.box.w);
      s += ", ";
      appendNumber(s, o.box.y + o.box.h);
      s += "], \"bbox_mode\": 0, \"category_id\": ";
      appendInt(s, o.cls);
      s += "}";
    }
    s += "], \"relations\": [";
    for (size_t k = 0; k < g.triplets.size(); ++k) {
      const Triplet& t = g.triplets[k];
      s += k ? ", [" : "[";
      appendInt(s, t.s);
      s += ", ";
      appendInt(s, t.o);
      s += ", ";
      appendInt(s, t.p);
      s += "]";
    }
    s += "]}";
    if (s.size() > (1 << 16)) {
      out.write(s);
      s.clear();
    }
  }
  s += "]}\n";
  out.write(s);
}


}  // namespace

std::string psgJsonText(const Dataset& dataset) {
  std::string text;
  JsonTextSink sink{text};
  writePsgText(dataset, sink);
  return text;
}

Status writePsgJson(const Dataset& dataset, const std::string& path) {
  auto out = BufferedOutput::toFile(path);
  if (!out) return out.error();
  writePsgText(dataset, **out);
  return (*out)->finish();
}


bool looksLikePsgJson(const std::string& path) {
  if (!path.ends_with(".json")) return false;
  const std::string head = jsonHead(path);
  return firstJsonChar(head) == '{' && (hasJsonKey(head, "thing_classes") || hasJsonKey(head, "predicate_classes"));
}

}  // namespace ogsgg
