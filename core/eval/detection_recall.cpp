#include "core/eval/detection_recall.h"

#include <algorithm>
#include <cstdio>
#include <unordered_map>

#include "core/ontology/scene_binding.h"
#include "core/util/text.h"

namespace ogsgg {

double intersectionOverUnion(const Box& a, const Box& b) {
  const double w = std::min(a.x + a.w, b.x + b.w) - std::max(a.x, b.x), h = std::min(a.y + a.h, b.y + b.h) - std::max(a.y, b.y);
  if (w <= 0 || h <= 0) return 0;
  const double inter = w * h, uni = a.w * a.h + b.w * b.h - inter;
  return uni > 0 ? inter / uni : 0;
}

size_t keepMostConfident(Dataset& detections, int maxPerImage) {
  size_t trimmed = 0;
  if (maxPerImage < 1) return 0;
  for (SceneGraph& g : detections.images) {
    if (g.objects.size() <= static_cast<size_t>(maxPerImage)) continue;
    ++trimmed;
    std::vector<int> order(g.objects.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    const auto confidence = [&](int i) { return g.objects[static_cast<size_t>(i)].score.value_or(2.f); };
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return confidence(a) > confidence(b); });
    order.resize(static_cast<size_t>(maxPerImage));
    std::sort(order.begin(), order.end());
    std::vector<int> newIndex(g.objects.size(), -1);
    std::vector<SceneObject> kept;
    for (int i : order) {
      newIndex[static_cast<size_t>(i)] = static_cast<int>(kept.size());
      kept.push_back(g.objects[static_cast<size_t>(i)]);
    }
    std::vector<Triplet> triplets;
    for (const Triplet& t : g.triplets)
      if (newIndex[static_cast<size_t>(t.s)] >= 0 && newIndex[static_cast<size_t>(t.o)] >= 0)
        triplets.push_back({newIndex[static_cast<size_t>(t.s)], t.p, newIndex[static_cast<size_t>(t.o)]});
    g.objects = std::move(kept);
    g.triplets = std::move(triplets);
  }
  return trimmed;
}

Status DetectionRecallOptions::check() const {
  if (levels.empty()) return makeError("levels: give at least one post-processing level");
  if (Ks.empty()) return makeError("Ks: give at least one K");
  for (int K : Ks)
    if (K < 1) return makeError("Ks: K must be at least 1, got " + std::to_string(K));
  if (k < 1) return makeError("k: the graph constraint must be at least 1");
  if (!(iou > 0 && iou <= 1)) return makeError("iou: must be in (0, 1]");
  return okStatus();
}

Result<DetectionRecallReport> evaluateDetections(const Dataset& test, const Dataset& detections, const ScoreSet& scores, const Ontology& ontology,
                                                 const DetectionRecallOptions& options) {
  if (auto s = options.check(); !s) return s.error();
  const int P = test.predicates.size();
  DetectionRecallReport report;
  report.Ks = options.Ks;
  std::sort(report.Ks.begin(), report.Ks.end());
  report.Ks.erase(std::unique(report.Ks.begin(), report.Ks.end()), report.Ks.end());
  report.k = options.k;
  report.iou = options.iou;
  // Detected classes as the test set's (by name; -1 when the test set has no such class: never a match).
  std::vector<int> testClass(static_cast<size_t>(detections.classes.size()), -1);
  for (int c = 0; c < detections.classes.size(); ++c)
    if (auto t = test.classes.find(detections.classes.name(c))) testClass[static_cast<size_t>(c)] = *t;
  std::unordered_map<std::string, const SceneGraph*> detected;
  for (const SceneGraph& g : detections.images) detected.emplace(g.id, &g);
  struct Pair {
    const SceneGraph* gt;
    const SceneGraph* det;  // null: no usable detections
    const ScoreTable* table;
  };
  std::vector<Pair> pairs;
  for (const SceneGraph& g : test.images) {
    if (g.triplets.empty()) continue;
    Pair p{&g, nullptr, nullptr};
    auto it = detected.find(g.id);
    if (it != detected.end() && it->second->objects.size() >= 2) {
      auto s = scores.images.find(g.id);
      const int n = static_cast<int>(it->second->objects.size());
      if (s == scores.images.end() || s->second.objects() != n || s->second.predicates() != P)
        return makeError("image " + printable(g.id, 80) + ": no score table of " + std::to_string(n) + " detected objects x " + std::to_string(P) +
                         " predicates");
      p.det = it->second;
      p.table = &s->second;
    } else {
      ++report.withoutDetections;
    }
    pairs.push_back(p);
  }
  report.images = pairs.size();
  const SceneBinding binding = SceneBinding::bind(ontology, detections.classes, test.predicates);
  const PostBinding pb{binding.predicates, binding.classes, binding.predicateOf};
  const int maxK = report.Ks.back();
  for (PostLevel level : options.levels) {
    const PostProcessor post(ontology, pb, level, options.implied, options.semantics);
    DetectionRecallRow row;
    row.level = level;
    std::map<int, double> recallSum;
    std::map<int, std::vector<double>> predicateSum;
    std::vector<size_t> predicateImages(static_cast<size_t>(P), 0);
    PostResult ranked;
    for (const Pair& pair : pairs) {
      const SceneGraph& gt = *pair.gt;
      std::vector<int> gtCount(static_cast<size_t>(P), 0);
      for (const Triplet& t : gt.triplets) ++gtCount[static_cast<size_t>(t.p)];
      for (int p = 0; p < P; ++p) predicateImages[static_cast<size_t>(p)] += gtCount[static_cast<size_t>(p)] > 0 ? 1 : 0;
      // The counted position (1-based) at which each annotated triplet is first matched; 0 = never within max K.
      std::vector<int> firstMatch(gt.triplets.size(), 0);
      if (pair.det) {
        post.run(*pair.det, *pair.table, options.k, maxK, ranked);
        int counted = 0;
        for (const RankedTriplet& r : ranked.ranked) {
          if (ranked.counts(r)) ++counted;
          const int position = std::max(counted, 1);
          const SceneObject& ds = pair.det->objects[static_cast<size_t>(r.s)];
          const SceneObject& dobj = pair.det->objects[static_cast<size_t>(r.o)];
          for (size_t g = 0; g < gt.triplets.size(); ++g) {
            const Triplet& t = gt.triplets[g];
            if (firstMatch[g] || t.p != r.p) continue;
            const SceneObject& gs = gt.objects[static_cast<size_t>(t.s)];
            const SceneObject& go = gt.objects[static_cast<size_t>(t.o)];
            if (testClass[static_cast<size_t>(ds.cls)] != gs.cls || testClass[static_cast<size_t>(dobj.cls)] != go.cls) continue;
            if (intersectionOverUnion(ds.box, gs.box) >= options.iou && intersectionOverUnion(dobj.box, go.box) >= options.iou) firstMatch[g] = position;
          }
        }
      }
      for (int K : report.Ks) {
        int matched = 0;
        std::vector<int> matchedOf(static_cast<size_t>(P), 0);
        for (size_t g = 0; g < gt.triplets.size(); ++g)
          if (firstMatch[g] && firstMatch[g] <= K) {
            ++matched;
            ++matchedOf[static_cast<size_t>(gt.triplets[g].p)];
          }
        recallSum[K] += static_cast<double>(matched) / static_cast<double>(gt.triplets.size());
        auto& sums = predicateSum[K];
        sums.resize(static_cast<size_t>(P), 0.0);
        for (int p = 0; p < P; ++p)
          if (gtCount[static_cast<size_t>(p)]) sums[static_cast<size_t>(p)] += static_cast<double>(matchedOf[static_cast<size_t>(p)]) / gtCount[static_cast<size_t>(p)];
      }
    }
    for (int K : report.Ks) {
      row.recall[K] = pairs.empty() ? 0 : recallSum[K] / static_cast<double>(pairs.size());
      double mean = 0;
      for (int p = 0; p < P; ++p)
        if (predicateImages[static_cast<size_t>(p)]) mean += predicateSum[K][static_cast<size_t>(p)] / static_cast<double>(predicateImages[static_cast<size_t>(p)]);
      row.meanRecall[K] = P ? mean / P : 0;
    }
    report.rows.push_back(std::move(row));
  }
  return report;
}

std::string formatDetectionRecall(const DetectionRecallReport& r, ReportFormat format) {
  char iou[16];
  std::snprintf(iou, sizeof iou, "%g", r.iou);
  std::string out = std::string(format == ReportFormat::Markdown ? "## " : "") + "SGDet: the detector's boxes, k = " + std::to_string(r.k) +
                    " (a triplet matches when its predicate and both classes match and both boxes have IoU >= " + iou + "); " +
                    std::to_string(r.images) + " images, " + std::to_string(r.withoutDetections) + " without two detections" +
                    (r.maxDetections > 0 ? "; at most " + std::to_string(r.maxDetections) + " detections per image, the most confident (" +
                                               std::to_string(r.trimmed) + (r.trimmed == 1 ? " image had" : " images had") + " more)"
                                         : std::string()) +
                    "\n\n";
  std::vector<std::string> header{"level"};
  for (const char* metric : {"R", "mR"})
    for (int K : r.Ks) header.push_back(std::string(metric) + "@" + std::to_string(K));
  std::vector<std::vector<std::string>> lines{header};
  for (const DetectionRecallRow& row : r.rows) {
    std::vector<std::string> cells{postLevelName(row.level)};
    for (const auto* values : {&row.recall, &row.meanRecall})
      for (int K : r.Ks) {
        char buf[16];
        std::snprintf(buf, sizeof buf, "%.1f", 100 * values->at(K));
        cells.push_back(buf);
      }
    lines.push_back(cells);
  }
  std::vector<size_t> width(header.size(), 0);
  for (const auto& l : lines)
    for (size_t c = 0; c < l.size(); ++c) width[c] = std::max(width[c], l[c].size());
  for (size_t i = 0; i < lines.size(); ++i) {
    std::string line = format == ReportFormat::Markdown ? "|" : "";
    for (size_t c = 0; c < lines[i].size(); ++c) {
      std::string cell = lines[i][c];
      cell.resize(width[c], ' ');
      line += format == ReportFormat::Markdown ? " " + cell + " |" : (c ? "  " : "") + cell;
    }
    out += line + "\n";
    if (i == 0 && format == ReportFormat::Markdown) {
      std::string rule = "|";
      for (size_t c = 0; c < width.size(); ++c) rule += std::string(width[c] + 2, '-') + "|";
      out += rule + "\n";
    }
  }
  return out;
}

}  // namespace ogsgg
