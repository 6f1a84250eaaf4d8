#include "core/scene/formats/gqa_tags.h"

#include <simdjson.h>

#include "core/util/text.h"

namespace ogsgg {

Result<ImageTags> readGqaTags(const std::string& path) {
  std::string text;
  if (!readTextFile(path, text)) return makeFileError(path, readProblem(path));
  simdjson::dom::parser parser;
  simdjson::dom::object root;
  if (parser.parse(text).get_object().get(root) != simdjson::SUCCESS)
    return makeFileError(path, "is not a GQA scene-graph file (a JSON object keyed by image id)");
  ImageTags out;
  for (auto image : root) {
    simdjson::dom::object fields;
    if (image.value.get_object().get(fields) != simdjson::SUCCESS) {
      Error e = makeFileError(path, "is not an object");
      e.field = std::string(image.key);
      return e;
    }
    auto& tags = out[std::string(image.key)];
    for (auto field : fields) {
      std::string_view value;
      if (field.value.get_string().get(value) == simdjson::SUCCESS) tags.emplace(std::string(field.key), std::string(value));
    }
  }
  return out;
}

size_t applyTags(Dataset& dataset, const ImageTags& tags) {
  size_t n = 0;
  for (SceneGraph& g : dataset.images) {
    auto it = tags.find(g.id);
    if (it == tags.end()) continue;
    for (const auto& [k, v] : it->second) g.tags[k] = v;
    ++n;
  }
  return n;
}

}  // namespace ogsgg
