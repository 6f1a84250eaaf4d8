#include "core/eval/score_table.h"

#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>
#include <zip.h>

#include "core/util/atomic_file.h"
#include "core/util/npy.h"
#include "core/util/text.h"

namespace ogsgg {
namespace {

namespace fs = std::filesystem;

// Object count from a row count r = n(n−1); -1 when r is not of that form.
int objectsForRows(size_t rows) {
  if (rows == 0) return -1;
  const int n = static_cast<int>((1 + std::sqrt(1.0 + 4.0 * static_cast<double>(rows))) / 2 + 0.5);
  return static_cast<size_t>(n) * static_cast<size_t>(n - 1) == rows ? n : -1;
}

Result<ScoreSet> readZip(const std::string& path) {
  int err = 0;
  zip_t* z = zip_open(path.c_str(), ZIP_RDONLY, &err);
  if (!z) {
    zip_error_t ze;
    zip_error_init_with_code(&ze, err);
    std::string why = zip_error_strerror(&ze);
    zip_error_fini(&ze);
    return makeFileError(path, "is not a readable zip of .npy score arrays: " + why);
  }
  ScoreSet set;
  const zip_int64_t entries = zip_get_num_entries(z, 0);
  for (zip_int64_t i = 0; i < entries; ++i) {
    const char* entryName = zip_get_name(z, static_cast<zip_uint64_t>(i), 0);
    if (!entryName) continue;
    std::string name = entryName;
    if (name.ends_with("/")) continue;
    const std::string where = path + ":" + name;
    if (!name.ends_with(".npy")) {
      zip_close(z);
      return makeFileError(where, "is not a .npy entry (the score zip holds <image id>.npy files)");
    }
    zip_stat_t st;
    zip_stat_index(z, static_cast<zip_uint64_t>(i), 0, &st);
    std::string bytes(static_cast<size_t>(st.size), '\0');
    zip_file_t* f = zip_fopen_index(z, static_cast<zip_uint64_t>(i), 0);
    const zip_int64_t got = f ? zip_fread(f, bytes.data(), bytes.size()) : -1;
    if (f) zip_fclose(f);
    if (got != static_cast<zip_int64_t>(bytes.size())) {
      zip_close(z);
      return makeFileError(where, "cannot be read from the zip (damaged?)");
    }
    auto array = decodeNpyFloat(bytes, where);
    if (!array) {
      zip_close(z);
      return array.error();
    }
    if (array->shape.size() != 2) {
      zip_close(z);
      return makeFileError(where, "must be a 2-d array n(n-1) x P");
    }
    const std::string id = fs::path(name).stem().string();
    const int n = objectsForRows(array->shape[0]);
    if (n < 0) {
      set.unshapedRows[id] = array->shape[0];
      continue;
    }
    ScoreTable t(n, static_cast<int>(array->shape[1]));
    t.data() = std::move(array->data);
    set.images[id] = std::move(t);
  }
  zip_close(z);
  return set;
}

Result<ScoreSet> readJson(const std::string& path) {
  std::string text;
  if (!readFile(path, text)) return makeFileError(path, "cannot be read");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    return makeFileError(path, std::string("is not valid JSON: ") + e.what());
  }
  ScoreSet set;
  if (!j.is_object() || !j.contains("images") || !j["images"].is_array()) return makeFileError(path, "must hold {\"predicates\", \"images\": [...]}");
  if (j.contains("predicates"))
    for (const auto& p : j["predicates"]) set.predicates.push_back(p.get<std::string>());
  for (size_t i = 0; i < j["images"].size(); ++i) {
    const auto& img = j["images"][i];
    const std::string where = "images[" + std::to_string(i) + "]";
    if (!img.contains("id") || !img.contains("objects") || !img.contains("scores") || !img["scores"].is_array()) {
      Error e = makeFileError(path, "needs id, objects and scores");
      e.field = where;
      return e;
    }
    const std::string id = img["id"].is_string() ? img["id"].get<std::string>() : std::to_string(img["id"].get<long long>());
    const int n = img["objects"].get<int>();
    const auto& rows = img["scores"];
    const int p = rows.empty() ? static_cast<int>(set.predicates.size()) : static_cast<int>(rows[0].size());
    ScoreTable t(n, p);
    if (static_cast<int>(rows.size()) != t.rows()) {
      Error e = makeFileError(path, "image " + id + " has " + std::to_string(rows.size()) + " score rows; " + std::to_string(n) +
                                        " objects need n(n-1) = " + std::to_string(t.rows()));
      e.field = where;
      return e;
    }
    for (int r = 0; r < t.rows(); ++r) {
      if (static_cast<int>(rows[static_cast<size_t>(r)].size()) != p) {
        Error e = makeFileError(path, "score rows of image " + id + " differ in length");
        e.field = where;
        return e;
      }
      for (int k = 0; k < p; ++k) {
        const auto& v = rows[static_cast<size_t>(r)][static_cast<size_t>(k)];
        t.at(r, k) = v.is_number() ? v.get<float>() : std::nanf("");
      }
    }
    set.images[id] = std::move(t);
  }
  return set;
}

}  // namespace

ScoreTable::ScoreTable(int objects, int predicates, float fill)
    : m_objects(objects), m_predicates(predicates), m_scores(static_cast<size_t>(std::max(0, objects * (objects - 1)) * predicates), fill) {}

Result<ScoreSet> readScores(const std::string& path) {
  if (!fs::exists(path)) return makeFileError(path, "no such file");
  if (path.ends_with(".json")) return readJson(path);
  return readZip(path);
}

Status writeScores(const ScoreSet& scores, const std::string& path) {
  if (path.ends_with(".json")) {
    nlohmann::json j;
    j["predicates"] = scores.predicates;
    j["images"] = nlohmann::json::array();
    for (const auto& [id, t] : scores.images) {
      nlohmann::json rows = nlohmann::json::array();
      for (int r = 0; r < t.rows(); ++r) {
        nlohmann::json row = nlohmann::json::array();
        for (int k = 0; k < t.predicates(); ++k) row.push_back(std::isfinite(t.at(r, k)) ? nlohmann::json(t.at(r, k)) : nlohmann::json());
        rows.push_back(std::move(row));
      }
      j["images"].push_back({{"id", id}, {"objects", t.objects()}, {"scores", std::move(rows)}});
    }
    return writeFileAtomic(path, j.dump() + "\n");
  }
  // Build the zip beside the target, then rename it into place.
  const std::string tmp = path + ".partial";
  std::remove(tmp.c_str());
  int err = 0;
  zip_t* z = zip_open(tmp.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
  if (!z) return makeFileError(path, "cannot create the zip");
  std::vector<std::string> buffers;  // libzip reads the sources at zip_close
  buffers.reserve(scores.images.size());
  for (const auto& [id, t] : scores.images) {
    buffers.push_back(encodeNpyFloat32(t.data(), {static_cast<size_t>(t.rows()), static_cast<size_t>(t.predicates())}));
    zip_source_t* src = zip_source_buffer(z, buffers.back().data(), buffers.back().size(), 0);
    if (!src || zip_file_add(z, (id + ".npy").c_str(), src, ZIP_FL_OVERWRITE) < 0) {
      if (src) zip_source_free(src);
      zip_discard(z);
      return makeFileError(path, "cannot add " + id + ".npy to the zip");
    }
  }
  if (zip_close(z) != 0) {
    zip_discard(z);
    return makeFileError(path, "cannot write the zip");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) return makeFileError(path, "cannot replace the file");
  return okStatus();
}

Status checkScores(const ScoreSet& scores, const Dataset& dataset, int predicates, const std::string& file) {
  for (const SceneGraph& g : dataset.images) {
    const int n = static_cast<int>(g.objects.size());
    if (n < 2) continue;
    const auto odd = scores.unshapedRows.find(g.id);
    auto it = scores.images.find(g.id);
    if (it == scores.images.end() && odd == scores.unshapedRows.end()) return makeFileError(file, "has no scores for image " + g.id);
    const size_t rows = odd != scores.unshapedRows.end() ? odd->second : static_cast<size_t>(it->second.rows());
    const ScoreTable* t = it != scores.images.end() ? &it->second : nullptr;
    if (!t || t->objects() != n)
      return makeFileError(file, "image " + g.id + ": " + std::to_string(rows) + " score rows, but its " + std::to_string(n) +
                                     " objects make n(n-1) = " + std::to_string(n * (n - 1)) + " pairs");
    if (t->predicates() != predicates)
      return makeFileError(file, "image " + g.id + ": " + std::to_string(t->predicates()) + " score columns, expected " +
                                     std::to_string(predicates) + " predicates");
  }
  return okStatus();
}

std::vector<std::vector<int>> columnsByName(const std::vector<std::string>& names, const std::vector<std::string>& wanted) {
  std::vector<std::vector<int>> columnOf(wanted.size());
  for (size_t t = 0; t < wanted.size(); ++t)
    for (size_t c = 0; c < names.size(); ++c)
      if (matchKey(names[c]) == matchKey(wanted[t])) columnOf[t].push_back(static_cast<int>(c));
  return columnOf;
}

ScoreTable adaptScores(const ScoreTable& source, const std::vector<std::vector<int>>& sourcesOf) {
  ScoreTable out(source.objects(), static_cast<int>(sourcesOf.size()));
  for (int r = 0; r < source.rows(); ++r)
    for (size_t t = 0; t < sourcesOf.size(); ++t) {
      double sum = 0;
      int n = 0;
      for (int s : sourcesOf[t]) {
        const float v = source.at(r, s);
        if (std::isfinite(v)) {
          sum += v;
          ++n;
        }
      }
      out.at(r, static_cast<int>(t)) = n ? static_cast<float>(sum / n) : std::nanf("");
    }
  return out;
}

}  // namespace ogsgg
