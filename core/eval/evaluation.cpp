#include "core/eval/evaluation.h"

#include "core/eval/incremental_evaluation.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <sstream>

#include "core/util/text.h"

#include <nlohmann/json.hpp>

namespace ogsgg {

Status EvaluationOptions::check() const {
  if (levels.empty()) return makeError("levels: give at least one post-processing level");
  if (Ks.empty()) return makeError("Ks: give at least one K");
  for (int K : Ks)
    if (K < 1) return makeError("Ks: K must be at least 1, got " + std::to_string(K));
  for (int k : ks)
    if (k < 1) return makeError("ks: the graph constraint k must be at least 1, got " + std::to_string(k));
  return okStatus();
}

std::string postName(const EvaluationRow& row) {
  if (row.level != PostLevel::Axioms || row.implied == ImpliedTriplets::Free) return postLevelName(row.level);
  return row.implied == ImpliedTriplets::Count ? "axioms (implied counted)" : "axioms (no implied)";
}

TrainingTriplets trainingTriplets(const Dataset& train) {
  TrainingTriplets out;
  for (const SceneGraph& g : train.images)
    for (const Triplet& t : g.triplets)
      out.add(train.classes.name(g.objects[static_cast<size_t>(t.s)].cls), train.predicates.name(t.p),
              train.classes.name(g.objects[static_cast<size_t>(t.o)].cls));
  return out;
}

Status evaluate(const Dataset& test, const ScoreSet& scores, const Ontology& ontology, const SceneBinding& binding,
                const TrainingTriplets* train, const EvaluationOptions& options, const std::string& variant, EvaluationReport& report) {
  // The ontology is the caller's: a shared pointer that does not own it.
  auto whole = IncrementalEvaluation::make(std::shared_ptr<const Ontology>(std::shared_ptr<const Ontology>(), &ontology), test.classes, test.predicates,
                                           train, options, &binding);
  if (!whole) return whole.error();
  std::vector<const ScoreTable*> tables(test.images.size(), nullptr);
  for (size_t i = 0; i < test.images.size(); ++i) {
    const SceneGraph& g = test.images[i];
    if (!IncrementalEvaluation::evaluates(g)) continue;
    auto it = scores.images.find(g.id);
    if (it == scores.images.end()) return makeError("image " + g.id + " has no score table (run checkScores first)");
    tables[i] = &it->second;
  }
  // Fixed chunks merged in order: the numbers do not depend on the thread count.
  const size_t chunk = 256, chunks = (test.images.size() + chunk - 1) / chunk;
  std::vector<IncrementalEvaluation> parts(chunks, whole->emptyCopy());
  std::vector<Status> errors(chunks, okStatus());
  const bool finished = parallelFor(chunks, options.run, [&](size_t c) {
    for (size_t i = c * chunk; i < std::min(test.images.size(), (c + 1) * chunk) && errors[c]; ++i) {
      if (tables[i]) errors[c] = parts[c].add(test.images[i], *tables[i]);
      else parts[c].skip();
    }
  });
  if (!finished) return cancelledError("evaluation");
  for (size_t c = 0; c < chunks; ++c) {
    if (!errors[c]) return errors[c];
    whole->merge(parts[c]);
  }
  return whole->appendTo(report, variant);
}

ReportFormat reportFormatFor(const std::string& path) {
  if (path.ends_with(".md")) return ReportFormat::Markdown;
  if (path.ends_with(".csv")) return ReportFormat::Csv;
  if (path.ends_with(".json")) return ReportFormat::Json;
  return ReportFormat::Text;
}

namespace {

std::string pct(double v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.1f", 100 * v);
  return buf;
}

struct Column {
  std::string group;  // "R@K (k = 1)"
  int K;
  std::function<double(const MetricValues&)> get;
  int k;
};

std::vector<std::vector<Column>> tables(const EvaluationReport& r) {
  auto kName = [&](int k) { return k == static_cast<int>(r.predicates.size()) ? std::to_string(k) + " = P" : std::to_string(k); };
  std::vector<std::vector<Column>> out;
  auto table = [&](std::vector<std::pair<std::string, std::function<double(const MetricValues&)>>> metrics) {
    std::vector<Column> cols;
    for (auto& [name, get] : metrics)
      for (int k : r.ks)
        for (int K : r.Ks) cols.push_back({name + " (k = " + kName(k) + ")", K, get, k});
    out.push_back(std::move(cols));
  };
  table({{"R@K", [](const MetricValues& v) { return v.recall; }}, {"mR@K", [](const MetricValues& v) { return v.meanRecall; }}});
  std::vector<std::pair<std::string, std::function<double(const MetricValues&)>>> second{
      {"R@K global", [](const MetricValues& v) { return v.recallGlobal; }}};
  if (r.zeroShot) {
    second.insert(second.begin(), {"zR@K", [](const MetricValues& v) { return v.zeroShot; }});
    second.push_back({"zR@K global", [](const MetricValues& v) { return v.zeroShotGlobal; }});
  }
  table(second);
  return out;
}

}  // namespace

std::string formatReport(const EvaluationReport& r, ReportFormat format) {
  std::ostringstream out;
  const std::string divisor = r.divisor == RecallDivisor::MinKGt ? "min(K, |GT|)" : "|GT|";
  if (format == ReportFormat::Json) {
    nlohmann::json j;
    j["predicates"] = r.predicates;
    j["K"] = r.Ks;
    j["k"] = r.ks;
    j["divisor"] = divisor;
    j["images_evaluated"] = r.imagesEvaluated;
    j["images_skipped"] = r.imagesSkipped;
    j["rows"] = nlohmann::json::array();
    for (const EvaluationRow& row : r.rows) {
      // A row without a variant name (the Python Evaluator's) has no "variant" member.
      nlohmann::json jr{{"variant", row.variant}, {"post", postLevelName(row.level)}, {"metrics", nlohmann::json::array()}};
      if (row.variant.empty()) jr.erase("variant");
      if (row.level == PostLevel::Axioms) jr["implied"] = impliedName(row.implied);
      for (const auto& [k, byK] : row.values)
        for (const auto& [K, v] : byK) {
          nlohmann::json per = nlohmann::json::object();
          for (size_t p = 0; p < v.perPredicate.size(); ++p)
            per[r.predicates[p]] = std::isnan(v.perPredicate[p]) ? nlohmann::json() : nlohmann::json(v.perPredicate[p]);
          nlohmann::json m{{"k", k}, {"K", K}, {"R", v.recall}, {"mR", v.meanRecall}, {"R_global", v.recallGlobal}, {"images", v.images},
                           {"per_predicate_R", per}};
          if (r.zeroShot) {
            m["zR"] = v.zeroShot;
            m["zR_global"] = v.zeroShotGlobal;
            m["zero_shot_images"] = v.zeroShotImages;
          }
          jr["metrics"].push_back(std::move(m));
        }
      j["rows"].push_back(std::move(jr));
    }
    return j.dump(1) + "\n";
  }
  if (format == ReportFormat::Csv) {
    out << "variant,post,metric,k,K,value\n";
    for (const EvaluationRow& row : r.rows)
      for (const auto& cols : tables(r))
        for (const Column& c : cols)
          out << '"' << row.variant << "\"," << postName(row) << ',' << c.group.substr(0, c.group.find(" (")) << ',' << c.k << ','
              << c.K << ',' << 100 * c.get(row.values.at(c.k).at(c.K)) << '\n';
    return out.str();
  }
  const bool md = format == ReportFormat::Markdown;
  out << (md ? "" : "") << "Predicate detection, " << r.imagesEvaluated << " images (" << r.imagesSkipped
      << " skipped: fewer than two objects or no GT); recall divided by " << divisor << "; values in %.\n\n";
  for (const auto& cols : tables(r)) {
    // Header: variant | post | one column per (group, K).
    std::vector<std::string> header{"Variant", "Post"};
    for (const Column& c : cols) header.push_back(c.group + " @" + std::to_string(c.K));
    std::vector<std::vector<std::string>> lines;
    for (const EvaluationRow& row : r.rows) {
      std::vector<std::string> line{row.variant, postName(row)};
      for (const Column& c : cols) line.push_back(pct(c.get(row.values.at(c.k).at(c.K))));
      lines.push_back(std::move(line));
    }
    if (md) {
      out << "| " << join(header, " | ") << " |\n|";
      for (size_t i = 0; i < header.size(); ++i) out << (i < 2 ? "---|" : "---:|");
      out << "\n";
      for (const auto& l : lines) out << "| " << join(l, " | ") << " |\n";
      out << "\n";
    } else {
      std::vector<size_t> width(header.size());
      for (size_t i = 0; i < header.size(); ++i) {
        width[i] = header[i].size();
        for (const auto& l : lines) width[i] = std::max(width[i], l[i].size());
      }
      auto put = [&](const std::vector<std::string>& cells) {
        for (size_t i = 0; i < cells.size(); ++i)
          out << (i ? "  " : "") << (i < 2 ? cells[i] + std::string(width[i] - cells[i].size(), ' ') : std::string(width[i] - cells[i].size(), ' ') + cells[i]);
        out << "\n";
      };
      put(header);
      for (const auto& l : lines) put(l);
      out << "\n";
    }
  }
  return out.str();
}

}  // namespace ogsgg
