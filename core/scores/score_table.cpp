#include "core/scores/score_table.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>

#include <nlohmann/json.hpp>
#include <unistd.h>
#include <zip.h>

#include "core/util/atomic_file.h"
#include "core/util/json_document.h"
#include "core/util/npy.h"
#include "core/util/text.h"

namespace ogsgg {
namespace {

// Beyond this an entry is refused before anything is allocated (a 2,000-object image at P = 100 is 1.6 GB).
// More objects than this in one image is not a scene graph (and n(n-1)·P would overflow).
constexpr long long kMaxScoreObjects = 20000;
constexpr zip_uint64_t kMaxScoreEntryBytes = zip_uint64_t{2} << 30;

namespace fs = std::filesystem;


// A zip entry of ours is "<image id>.npy" in the zip's root: an id that is a path, or could be read as
// one by an unzip tool, is refused rather than rewritten (two ids must never meet in one entry).
std::string entryNameProblem(const std::string& id) {
  if (id.empty()) return "it is empty";
  if (id == "." || id == "..") return "it is . or ..";
  for (unsigned char c : id) {
    if (c == '/' || c == '\\') return "it holds a slash";
    if (c < 0x20 || c == 0x7F) return "it holds a control character";
  }
  return {};
}

Result<ScoreSet> readZip(const std::string& path) {
  int err = 0;
  if (const std::string why = fileProblem(path); !why.empty()) return makeFileError(path, why);
  zip_t* z = zip_open(path.c_str(), ZIP_RDONLY | ZIP_CHECKCONS, &err);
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
    // The declared size is a claim: it bounds the buffer, and the entry must end exactly there. Reading
    // to the end is also what makes libzip check the entry's CRC.
    zip_stat_t st;
    zip_stat_init(&st);
    if (zip_stat_index(z, static_cast<zip_uint64_t>(i), 0, &st) != 0 || !(st.valid & ZIP_STAT_SIZE)) {
      zip_close(z);
      return makeFileError(where, "has no readable size in the zip directory (damaged?)");
    }
    if (st.size > kMaxScoreEntryBytes) {
      zip_close(z);
      return makeFileError(where, "claims " + std::to_string(st.size) + " bytes; a score array larger than 512 MiB is refused");
    }
    std::string bytes(static_cast<size_t>(std::min<zip_uint64_t>(st.size, 4096)), '\0');
    zip_file_t* f = zip_fopen_index(z, static_cast<zip_uint64_t>(i), 0);
    zip_int64_t got = f ? 0 : -1;
    // The .npy header first: the size its shape needs must be the size the entry declares, before the rest is
    // inflated (a forged entry of 1.5 GB was inflated whole before its header was looked at).
    while (f && got >= 0 && static_cast<size_t>(got) < bytes.size()) {
      const zip_int64_t n = zip_fread(f, bytes.data() + got, bytes.size() - static_cast<size_t>(got));
      if (n <= 0) {
        got = n < 0 ? -1 : got;
        break;
      }
      got += n;
    }
    if (got == static_cast<zip_int64_t>(bytes.size())) {
      auto layout = readNpyHeaderInfo(bytes, where);
      if (layout && layout->dataStart + layout->dataBytes != st.size) {
        if (f) zip_fclose(f);
        zip_close(z);
        return makeFileError(where, "declares " + std::to_string(st.size) + " bytes, but its .npy header needs " +
                                        std::to_string(layout->dataStart + layout->dataBytes) + " (damaged or forged)");
      }
    }
    bytes.resize(static_cast<size_t>(st.size));
    while (f && got >= 0 && static_cast<zip_uint64_t>(got) < st.size) {
      const zip_int64_t n = zip_fread(f, bytes.data() + got, st.size - static_cast<zip_uint64_t>(got));
      if (n <= 0) {
        got = n < 0 ? -1 : got;
        break;
      }
      got += n;
    }
    char extra = 0;
    const zip_int64_t tail = f && got >= 0 ? zip_fread(f, &extra, 1) : 0;  // 0 at the end; -1 on a CRC or data error
    const std::string reason = f ? zip_error_strerror(zip_file_get_error(f)) : zip_error_strerror(zip_get_error(z));
    if (f) zip_fclose(f);
    if (got != static_cast<zip_int64_t>(st.size) || tail != 0) {
      zip_close(z);
      if (tail > 0) return makeFileError(where, "holds more data than the zip directory declares (damaged or forged)");
      return makeFileError(where, "cannot be read from the zip: " + reason + " (damaged?)");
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
    if (name.find('/') != std::string::npos || name.find('\\') != std::string::npos) {
      zip_close(z);
      return makeFileError(path, "entry \"" + printable(name, 120) + "\" is not in the zip's root (score zips hold <image id>.npy entries)");
    }
    const std::string id = fs::path(name).stem().string();
    if (set.images.count(id) || set.unshapedRows.count(id)) {
      zip_close(z);
      return makeFileError(path, "holds two entries for image " + printable(id, 80));
    }
    const int n = ScoreTable::objectsForRows(array->shape[0]);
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
  if (!readTextFile(path, text)) return makeFileError(path, readProblem(path));
  auto parsed = parseJsonDocument(text, path);
  if (!parsed) return parsed.error();
  const nlohmann::json& j = *parsed;
  auto fail = [&](const std::string& field, const std::string& why) {
    Error e = makeFileError(path, why);
    e.field = field;
    return e;
  };
  ScoreSet set;
  if (!j.is_object() || !j.contains("images") || !j["images"].is_array()) return makeFileError(path, "must hold {\"predicates\", \"images\": [...]}");
  if (j.contains("predicates")) {
    if (!j["predicates"].is_array()) return fail("predicates", "is not a list of names");
    for (size_t k = 0; k < j["predicates"].size(); ++k) {
      if (!j["predicates"][k].is_string()) return fail("predicates[" + std::to_string(k) + "]", "is not a string");
      set.predicates.push_back(j["predicates"][k].get<std::string>());
    }
  }
  for (size_t i = 0; i < j["images"].size(); ++i) {
    const auto& img = j["images"][i];
    const std::string where = "images[" + std::to_string(i) + "]";
    if (!img.is_object() || !img.contains("id") || !img.contains("objects") || !img.contains("scores") || !img["scores"].is_array())
      return fail(where, "needs id, objects and scores");
    std::string id;
    if (img["id"].is_string()) id = img["id"].get<std::string>();
    else if (img["id"].is_number_integer()) id = std::to_string(img["id"].get<long long>());
    else return fail(where + ".id", "is not a string or an integer");
    if (!img["objects"].is_number_integer() || img["objects"].get<long long>() < 0 || img["objects"].get<long long>() > kMaxScoreObjects)
      return fail(where + ".objects", "must be an object count from 0 to " + std::to_string(kMaxScoreObjects));
    const int n = img["objects"].get<int>();
    const auto& rows = img["scores"];
    // The rows must be there before a table is made: a count is a claim, the rows are the data.
    if (rows.size() != static_cast<size_t>(n) * static_cast<size_t>(std::max(0, n - 1)))
      return fail(where, "image " + printable(id, 80) + " has " + std::to_string(rows.size()) + " score rows; " + std::to_string(n) +
                             " objects need n(n-1) = " + std::to_string(static_cast<long long>(n) * std::max(0, n - 1)));
    const size_t p = rows.empty() ? set.predicates.size() : rows[0].is_array() ? rows[0].size() : 0;
    ScoreTable t(n, static_cast<int>(p));
    for (int r = 0; r < t.rows(); ++r) {
      const auto& row = rows[static_cast<size_t>(r)];
      if (!row.is_array() || row.size() != p) return fail(where, "score rows of image " + printable(id, 80) + " differ in length or are not lists");
      for (size_t k = 0; k < p; ++k) {
        const auto& v = row[k];
        // JSON has no infinities: they are written as the strings "inf" and "-inf" (null is NaN, "not allowed").
        const bool infinite = v.is_string() && (v.get_ref<const std::string&>() == "inf" || v.get_ref<const std::string&>() == "-inf");
        if (!v.is_number() && !v.is_null() && !infinite)
          return fail(where, "image " + printable(id, 80) + " has a score that is neither a number, \"inf\", \"-inf\" nor null");
        t.at(r, static_cast<int>(k)) = v.is_number() ? v.get<float>()
                                       : infinite    ? (v.get_ref<const std::string&>() == "inf" ? std::numeric_limits<float>::infinity()
                                                                                                  : -std::numeric_limits<float>::infinity())
                                                     : std::nanf("");
      }
    }
    if (set.images.count(id)) return fail(where + ".id", "repeats the image id " + printable(id, 80));
    set.images[id] = std::move(t);
  }
  return set;
}

}  // namespace

int ScoreTable::objectsForRows(size_t rows) {
  if (rows == 0) return -1;
  const int n = static_cast<int>((1 + std::sqrt(1.0 + 4.0 * static_cast<double>(rows))) / 2 + 0.5);
  return static_cast<size_t>(n) * static_cast<size_t>(n - 1) == rows ? n : -1;
}

ScoreTable::ScoreTable(int objects, int predicates, float fill)
    : m_objects(objects),
      m_predicates(predicates),
      m_scores(static_cast<size_t>(std::max(0, objects)) * static_cast<size_t>(std::max(0, objects - 1)) * static_cast<size_t>(std::max(0, predicates)),
               fill) {}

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
        for (int k = 0; k < t.predicates(); ++k) {
          const float v = t.at(r, k);
          row.push_back(std::isfinite(v) ? nlohmann::json(v) : std::isnan(v) ? nlohmann::json() : nlohmann::json(v > 0 ? "inf" : "-inf"));
        }
        rows.push_back(std::move(row));
      }
      j["images"].push_back({{"id", id}, {"objects", t.objects()}, {"scores", std::move(rows)}});
    }
    return writeFileAtomic(path, j.dump() + "\n");
  }
  // Build the zip beside the target, then rename it into place.
  for (const auto& [id, t] : scores.images)
    if (const std::string why = entryNameProblem(id); !why.empty())
      return makeFileError(path, "image id \"" + printable(id, 80) + "\" cannot name a zip entry: " + why);
  auto where = writeTargetOf(path);  // a symlink's target is replaced; a device or FIFO gets the zip's bytes
  if (!where) return where.error();
  const std::string tmp = where->direct ? (std::filesystem::temp_directory_path() / ("ogsgg-scores-" + std::to_string(::getpid()) + ".zip.partial")).string()
                                        : where->path + ".partial";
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
  if (where->direct) {  // the zip's bytes to the device or FIFO, as every direct write goes
    std::string bytes;
    const bool read = readFile(tmp, bytes);
    std::remove(tmp.c_str());
    if (!read) return makeFileError(path, "cannot read back the zip made for it");
    return writeFileAtomic(path, bytes);
  }
  if (std::rename(tmp.c_str(), where->path.c_str()) != 0) {
    std::remove(tmp.c_str());
    return makeFileError(path, "cannot replace the file");
  }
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

namespace {

Status missingColumns(const std::vector<std::vector<int>>& columnOf, const std::vector<std::string>& names, const std::vector<std::string>& wanted,
                      const std::string& file) {
  for (size_t j = 0; j < wanted.size(); ++j)
    if (columnOf[j].empty())
      return makeFileError(file, "the scores have no column for the predicate \"" + printable(wanted[j], 80) + "\" (their " +
                                     std::to_string(names.size()) + " columns are named " + printable(join(names, ", "), 160) +
                                     "); give a predicate map to adapt source predicates");
  return okStatus();
}

}  // namespace

Status alignScores(ScoreSet& scores, const std::vector<std::string>& wanted, const std::string& file, MissingColumn missing) {
  if (scores.predicates.empty() || scores.predicates == wanted) return okStatus();
  const std::vector<std::vector<int>> columnOf = columnsByName(scores.predicates, wanted);
  if (missing == MissingColumn::Error)
    if (auto s = missingColumns(columnOf, scores.predicates, wanted, file); !s) return s;
  const int names = static_cast<int>(scores.predicates.size());
  for (auto& [id, t] : scores.images) {
    if (t.predicates() != names)
      return makeFileError(file, "image " + printable(id, 80) + ": " + std::to_string(t.predicates()) + " score columns, but " +
                                     std::to_string(names) + " predicates are named");
    t = adaptScores(t, columnOf);
  }
  scores.predicates = wanted;
  return okStatus();
}

Result<ScoreTable> alignScores(const ScoreTable& table, const std::vector<std::string>& names, const std::vector<std::string>& wanted,
                               MissingColumn missing) {
  if (names.empty() || names == wanted) return table;
  if (table.predicates() != static_cast<int>(names.size()))
    return makeError("a score table has " + std::to_string(table.predicates()) + " columns, but " + std::to_string(names.size()) +
                     " predicates are named");
  const std::vector<std::vector<int>> columnOf = columnsByName(names, wanted);
  if (missing == MissingColumn::Error)
    if (auto s = missingColumns(columnOf, names, wanted, "scores"); !s) return s.error();
  return adaptScores(table, columnOf);
}

Status adaptScores(ScoreSet& scores, const std::vector<std::vector<int>>& sourcesOf, size_t sourceCount, const std::vector<std::string>& targets,
                   const std::string& file) {
  for (auto& [id, t] : scores.images) {
    if (t.predicates() != static_cast<int>(sourceCount))
      return makeFileError(file, "image " + printable(id, 80) + ": " + std::to_string(t.predicates()) + " score columns, but " +
                                     std::to_string(sourceCount) + " source predicates are named");
    t = adaptScores(t, sourcesOf);
  }
  scores.predicates = targets;
  return okStatus();
}

Status fitScores(ScoreSet& scores, const Dataset& dataset, const std::string& file, const ScoreFit& fit) {
  const std::vector<std::string> names = dataset.predicates.names();
  if (auto s = alignScores(scores, names, file, fit.missing); !s) return s;
  if (fit.everyImage) {
    if (auto s = checkScores(scores, dataset, static_cast<int>(names.size()), file); !s) return s;
  } else {
    for (const auto& [id, t] : scores.images)
      if (t.predicates() != static_cast<int>(names.size()))
        return makeFileError(file, "image " + printable(id, 80) + " has " + std::to_string(t.predicates()) + " score columns, but the dataset has " +
                                       std::to_string(names.size()) + " predicates");
  }
  scores.predicates = names;
  return okStatus();
}

Result<ScoreSet> readScoresFor(const std::string& path, const Dataset& dataset, const ScoreFit& fit) {
  auto scores = readScores(path);
  if (!scores) return scores.error();
  if (auto s = fitScores(*scores, dataset, path, fit); !s) return s.error();
  return scores;
}

}  // namespace ogsgg
