#include "core/scores/sgb_predictions.h"

#include <cmath>
#include <filesystem>
#include <limits>

#include "core/scene/formats/json_support.h"

namespace ogsgg {
namespace {

using simdjson::dom::array;
using simdjson::dom::element;
using simdjson::dom::object;

// An image's boxes are held as a dense table of every ordered pair: their number is bounded (Scene-Graph-Benchmark
// keeps 80 detections an image).
constexpr size_t kMaxBoxes = 300;

std::vector<element> elements(array a) {
  std::vector<element> out;
  for (element e : a) out.push_back(e);
  return out;
}

Status names(element info, const char* key, std::vector<std::string>& out, const std::string& file) {
  element v;
  array list;
  if (info[key].get(v) || v.get_array().get(list)) return fieldError(file, key, "missing or not a list of names");
  size_t i = 0;
  for (element n : list) {
    std::string_view s;
    if (n.get_string().get(s)) return fieldError(file, std::string(key) + "[" + std::to_string(i) + "]", "is not a string");
    out.emplace_back(s);
    ++i;
  }
  return okStatus();
}

}  // namespace

std::string predictionInfoPathFor(const std::string& predictionsPath) {
  const std::filesystem::path p(predictionsPath);
  return (p.has_parent_path() ? p.parent_path() / "custom_data_info.json" : std::filesystem::path("custom_data_info.json")).string();
}

Result<PredictionsWithBoxes> parseSgbPredictions(const std::string& predictionsText, const std::string& infoText, const std::string& file,
                                                 const std::string& infoFile, const Vocabulary& testPredicates,
                                                 const std::vector<std::vector<int>>* sourcesOf) {
  simdjson::dom::parser infoParser, parser;
  element info, root;
  if (auto s = parseJsonDom(infoParser, infoText, infoFile, info); !s) return s.error();
  if (auto s = parseJsonDom(parser, predictionsText, file, root); !s) return s.error();
  std::vector<std::string> files, classes, predicates;
  for (auto [key, into] : {std::pair{"idx_to_files", &files}, std::pair{"ind_to_classes", &classes}, std::pair{"ind_to_predicates", &predicates}})
    if (auto s = names(info, key, *into, infoFile); !s) return s.error();
  PredictionsWithBoxes out;
  for (const std::string& c : classes) {
    if (out.detections.classes.find(c)) return fieldError(infoFile, "ind_to_classes", "repeats the class \"" + c + "\"");
    out.detections.classes.add(c);
  }
  out.detections.predicates = testPredicates;
  out.scores.predicates = testPredicates.names();
  // The rel_all_scores columns (0 is the background) of each test predicate: by name, or a predicate map's sources.
  std::vector<std::vector<int>> columns(static_cast<size_t>(testPredicates.size()));
  if (sourcesOf) {
    if (sourcesOf->size() != columns.size()) return makeError("internal: a predicate map for another list of predicates");
    std::vector<bool> used(predicates.size(), false);
    for (size_t p = 0; p < columns.size(); ++p)
      for (int j : (*sourcesOf)[p])
        if (j >= 0 && static_cast<size_t>(j) + 1 < predicates.size()) {
          columns[p].push_back(j + 1);
          used[static_cast<size_t>(j) + 1] = true;
        }
    for (size_t j = 1; j < predicates.size(); ++j)
      if (!used[j]) out.unmatchedPredicates.push_back(predicates[j]);
  } else {
    for (size_t j = 1; j < predicates.size(); ++j) {
      const auto p = testPredicates.find(predicates[j]);
      if (p) columns[static_cast<size_t>(*p)].push_back(static_cast<int>(j));
      else out.unmatchedPredicates.push_back(predicates[j]);
    }
  }
  object images;
  if (root.get_object().get(images)) return makeFileError(file, "is not an object of image indices (Scene-Graph-Benchmark's custom_prediction.json)");
  for (auto [key, img] : images) {
    const std::string where = std::string(key);
    int64_t index = -1;
    const std::string k(key);
    if (k.empty() || k.size() > 9 || k.find_first_not_of("0123456789") != std::string::npos) return fieldError(file, where, "is not an image index");
    index = std::stoll(k);
    if (index >= static_cast<int64_t>(files.size()))
      return fieldError(file, where, "is an image index outside the " + std::to_string(files.size()) + " files of " + infoFile);
    SceneGraph g;
    g.id = std::filesystem::path(files[static_cast<size_t>(index)]).stem().string();
    element v;
    array boxes, labels, boxScores;
    if (img["bbox"].get(v) || v.get_array().get(boxes)) return fieldError(file, where + ".bbox", "missing or not a list of boxes");
    if (img["bbox_labels"].get(v) || v.get_array().get(labels) || labels.size() != boxes.size())
      return fieldError(file, where + ".bbox_labels", "missing or not one label a box");
    if (img["bbox_scores"].get(v) || v.get_array().get(boxScores) || boxScores.size() != boxes.size())
      return fieldError(file, where + ".bbox_scores", "missing or not one score a box");
    if (boxes.size() > kMaxBoxes)
      return fieldError(file, where + ".bbox", std::to_string(boxes.size()) + " boxes: more than the " + std::to_string(kMaxBoxes) + " an image may have");
    const std::vector<element> labelList = elements(labels), scoreList = elements(boxScores);
    size_t b = 0;
    for (element box : boxes) {
      const std::string bf = where + ".bbox[" + std::to_string(b) + "]";
      array xy;
      double c[4];
      size_t n = 0;
      if (box.get_array().get(xy) || xy.size() != 4) return fieldError(file, bf, "is not [x1, y1, x2, y2]");
      for (element x : xy)
        if (x.get_double().get(c[n++])) return fieldError(file, bf, "holds something that is not a number");
      const Box bx{c[0], c[1], c[2] - c[0], c[3] - c[1]};
      if (const std::string why = boxProblem(bx); !why.empty()) return fieldError(file, bf, why);
      int64_t label;
      double score;
      if (!jsonInteger(labelList[b], label) || label < 0 || label >= static_cast<int64_t>(classes.size()))
        return fieldError(file, where + ".bbox_labels[" + std::to_string(b) + "]", "is not a class index of ind_to_classes");
      if (scoreList[b].get_double().get(score) || !(score >= 0 && score <= 1))
        return fieldError(file, where + ".bbox_scores[" + std::to_string(b) + "]", "is not a number from 0 to 1");
      g.objects.push_back({static_cast<int>(label), bx, static_cast<float>(score)});
      ++b;
    }
    const int n = static_cast<int>(g.objects.size());
    ScoreTable table(std::max(n, 0), testPredicates.size());
    array pairs, all;
    if (img["rel_pairs"].get(v) || v.get_array().get(pairs)) return fieldError(file, where + ".rel_pairs", "missing or not a list of [subject, object]");
    if (img["rel_all_scores"].get(v) || v.get_array().get(all) || all.size() != pairs.size())
      return fieldError(file, where + ".rel_all_scores", "missing or not one score list a pair");
    const std::vector<element> allList = elements(all);
    size_t r = 0;
    for (element pair : pairs) {
      const std::string pf = where + ".rel_pairs[" + std::to_string(r) + "]";
      array so, row;
      int64_t s = -1, o = -1;
      if (pair.get_array().get(so) || so.size() != 2) return fieldError(file, pf, "is not [subject, object]");
      const std::vector<element> ends = elements(so);
      if (!jsonInteger(ends[0], s) || !jsonInteger(ends[1], o)) return fieldError(file, pf, "is not [subject, object]");
      if (s < 0 || s >= n || o < 0 || o >= n || s == o) return fieldError(file, pf, "names no ordered pair of the image's " + std::to_string(n) + " boxes");
      if (allList[r].get_array().get(row) || row.size() != predicates.size())
        return fieldError(file, where + ".rel_all_scores[" + std::to_string(r) + "]",
                          "is not one score for the background and each of the " + std::to_string(predicates.size() - 1) + " predicates");
      const int at = ScoreTable::rowOf(static_cast<int>(s), static_cast<int>(o), n);
      const std::vector<element> cells = elements(row);
      for (int p = 0; p < testPredicates.size(); ++p) {
        double sum = 0;
        int finite = 0;
        for (int c : columns[static_cast<size_t>(p)]) {
          double x;
          if (cells[static_cast<size_t>(c)].get_double().get(x) || !std::isfinite(x))
            return fieldError(file, where + ".rel_all_scores[" + std::to_string(r) + "]", "holds something that is not a finite number");
          sum += x;
          ++finite;
        }
        if (finite) table.at(at, p) = static_cast<float>(sum / finite);
      }
      ++r;
    }
    if (n >= 2) out.scores.images[g.id] = std::move(table);
    out.detections.images.push_back(std::move(g));
  }
  return out;
}

Result<PredictionsWithBoxes> readSgbPredictions(const std::string& predictionsPath, const std::string& infoPath, const Vocabulary& testPredicates,
                                                const std::vector<std::vector<int>>* sourcesOf) {
  auto info = readJsonText(infoPath);
  if (!info) return info.error();
  auto text = readJsonText(predictionsPath);
  if (!text) return text.error();
  return parseSgbPredictions(*text, *info, predictionsPath, infoPath, testPredicates, sourcesOf);
}

Result<std::vector<std::string>> readSgbPredicateNames(const std::string& infoPath) {
  auto text = readJsonText(infoPath);
  if (!text) return text.error();
  simdjson::dom::parser parser;
  element info;
  if (auto s = parseJsonDom(parser, *text, infoPath, info); !s) return s.error();
  std::vector<std::string> predicates;
  if (auto s = names(info, "ind_to_predicates", predicates, infoPath); !s) return s.error();
  if (!predicates.empty()) predicates.erase(predicates.begin());  // the background
  return predicates;
}

}  // namespace ogsgg
