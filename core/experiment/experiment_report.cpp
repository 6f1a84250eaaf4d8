#include "core/experiment/experiment_report.h"

#include <cmath>
#include <map>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/eval/bootstrap.h"

namespace ogsgg {
namespace {

struct Stat {
  double mean = 0, sd = 0;
  size_t n = 0;
};
Stat stat(const std::vector<double>& v) {
  Stat s;
  s.n = v.size();
  if (v.empty()) return s;
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  for (double x : v) s.sd += (x - s.mean) * (x - s.mean);
  s.sd = v.size() > 1 ? std::sqrt(s.sd / static_cast<double>(v.size() - 1)) : 0;
  return s;
}

std::string fmt(double v, int digits = 1) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(digits);
  out << v;
  return out.str();
}
std::string signedFmt(double v) { return (v >= 0 ? "+" : "") + fmt(v); }

// A row of the tables: the same (model / training set, level, implied) in every seed's report that has it.
struct RowKey {
  std::string variant;
  PostLevel level;
  ImpliedTriplets implied;
  bool operator<(const RowKey& o) const {
    return std::tie(variant, level, implied) < std::tie(o.variant, o.level, o.implied);
  }
};
RowKey keyOf(const EvaluationRow& r) { return {r.variant, r.level, r.level == PostLevel::Axioms ? r.implied : ImpliedTriplets::Free}; }

class Rows {
 public:
  explicit Rows(const std::vector<EvaluationReport>& reports) : m_reports(reports) {}
  std::vector<const EvaluationRow*> find(const RowKey& key) const {
    std::vector<const EvaluationRow*> out;
    for (const EvaluationReport& r : m_reports)
      for (const EvaluationRow& row : r.rows)
        if (!(keyOf(row) < key) && !(key < keyOf(row))) out.push_back(&row);
    return out;
  }
  Stat value(const RowKey& key, int k, int K, double MetricValues::*field) const {
    std::vector<double> v;
    for (const EvaluationRow* row : find(key)) v.push_back(100 * (row->values.at(k).at(K).*field));
    return stat(v);
  }
  // The per-image values at (k, K), averaged over the seeds that have the row.
  Result<ImageValues> images(const RowKey& key, int k, int K, int predicates) const {
    std::vector<ImageValues> arms;
    for (const EvaluationRow* row : find(key)) arms.push_back(ImageValues::of(row->values.at(k).at(K), predicates));
    return meanOf(arms);
  }

 private:
  const std::vector<EvaluationReport>& m_reports;
};

}  // namespace

std::string experimentPostLabel(const EvaluationRow& row) {
  if (row.level == PostLevel::Axioms) return row.implied == ImpliedTriplets::Free ? "axioms (implied free)" : postName(row);
  return postLevelName(row.level);
}

Result<ExperimentReport> buildExperimentReport(const ExperimentReportInput& in) {
  const ExperimentOptions& o = *in.options;
  const std::vector<EvaluationReport>& reports = *in.reports;
  if (reports.empty() || reports.front().rows.empty()) return makeError("the experiment produced no evaluation");
  const int P = static_cast<int>(reports.front().predicates.size());
  const Rows rows(reports);
  ExperimentReport out;

  // Every number, per seed (CSV, JSON).
  out.csv = "seed,variant,post,implied,k,K,R,mR,zR\n";
  nlohmann::json json = nlohmann::json::array();
  for (size_t si = 0; si < reports.size(); ++si)
    for (const EvaluationRow& row : reports[si].rows)
      for (const auto& [k, byK] : row.values)
        for (const auto& [K, v] : byK) {
          const std::string implied = row.level == PostLevel::Axioms ? impliedName(row.implied) : "";
          out.csv += std::to_string(o.seeds[si]) + ",\"" + row.variant + "\"," + postLevelName(row.level) + "," + implied + "," + std::to_string(k) + "," +
                     std::to_string(K) + "," + fmt(100 * v.recall, 3) + "," + fmt(100 * v.meanRecall, 3) + "," + fmt(100 * v.zeroShot, 3) + "\n";
          json.push_back({{"seed", o.seeds[si]}, {"variant", row.variant}, {"post", postLevelName(row.level)}, {"implied", implied}, {"k", k}, {"K", K},
                          {"R", 100 * v.recall}, {"mR", 100 * v.meanRecall}, {"zR", 100 * v.zeroShot}, {"images", v.images}});
        }

  // The rows in first-seen order (the first seed has every model).
  std::vector<RowKey> order;
  std::map<RowKey, bool> seen;
  for (const EvaluationReport& r : reports)
    for (const EvaluationRow& row : r.rows)
      if (!seen[keyOf(row)]) {
        seen[keyOf(row)] = true;
        order.push_back(keyOf(row));
      }
  auto cell = [&](const RowKey& key, int k, int K, double MetricValues::*field) {
    const Stat s = rows.value(key, k, K, field);
    return reports.size() > 1 && s.n > 1 ? fmt(s.mean) + " ± " + fmt(s.sd) : fmt(s.mean);
  };
  auto label = [&](const RowKey& key) {
    EvaluationRow r;
    r.level = key.level;
    r.implied = key.implied;
    return experimentPostLabel(r);
  };

  std::string md = "# OG-SGG experiment: results\n\n";
  std::ostringstream setup;
  setup << "Source: " << (o.sourcePath.empty() ? "synthetic " + o.synthProfile + " world, " + std::to_string(o.synthImages) + " images per seed" : o.sourcePath)
        << "; test: " << in.testName << " (" << in.testImages << " images); ontology: " << o.ontologyPath << "; predicate map: " << o.predicateMapPath
        << " [" << o.mapName << "].\n\nSeeds: ";
  for (size_t i = 0; i < o.seeds.size(); ++i) setup << (i ? ", " : "") << o.seeds[i];
  if (o.imageSeeds > 0 && o.imageSeeds < o.seeds.size()) setup << " (VRD-RANS on the first " << o.imageSeeds << ")";
  setup << ". Training: at most " << o.epochs << " epochs, AdamW lr " << o.learningRate << ", early stopping patience " << o.patience
        << ". Simple Semantic-Positional and VRD-RANS use the CPU-sized mask branch (32×32 masks, convolutions 32-64-32): the paper's "
           "64×64 96-128-64 branch would not fit this machine's time. Run time: "
        << fmt(in.seconds / 60.0) << " min. Values in %, mean ± standard deviation over the seeds where there are several. At the axioms level "
        << "the implied inverse / symmetric triplets are " << (o.implied == ImpliedTriplets::Count ? "counted towards K" : impliedName(o.implied))
        << "; the \"axioms (implied free)\" rows let them in without taking a place, as the paper's figures do. Semantics: "
        << (o.semantics == Semantics::Paper ? "paper (domain, range and the characteristics only)"
                                            : "restrictions (also the ontology's ∀ / ≤ 0 / ≤ 1 class restrictions and property chains)")
        << ".\n\n";
  md += setup.str() + "## Datasets (as the paper's Table 2; first seed)\n\n```\n" + in.statsTable + "```\n\n";
  md += "## Predicate detection (as the paper's Table 3)\n\n";
  md += "| Model / training set | Post | R@20 k=1 | R@50 k=1 | R@100 k=1 | R@20 k=P | R@50 k=P | R@100 k=P | mR@20 k=1 | mR@50 k=1 | mR@100 k=1 | "
        "mR@20 k=P | mR@50 k=P | mR@100 k=P | zR@20 k=1 |\n";
  md += "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const RowKey& key : order) {
    const size_t n = rows.find(key).size();
    md += "| " + key.variant + (n < reports.size() ? " (" + std::to_string(n) + " seed" + (n > 1 ? "s" : "") + ")" : "") + " | " + label(key);
    for (auto field : {&MetricValues::recall, &MetricValues::meanRecall})
      for (int k : {1, P})
        for (int K : {20, 50, 100}) md += " | " + cell(key, k, K, field);
    md += " | " + cell(key, 1, 20, &MetricValues::zeroShot) + " |\n";
  }

  // Paired bootstrap over test images for each contrast the paper claims, R@20 and mR@20 at k = 1.
  md += "\n## Which differences are real (paired bootstrap over the " + std::to_string(in.testImages) + " test images)\n\n";
  md += "Each contrast resamples the test images " + std::to_string(o.bootstrapResamples) + " times (seed " + std::to_string(o.bootstrapSeed) +
        ") with replacement, the same images for both sides; per image the metric is the mean over the seeds. Δ is treatment − baseline in "
        "points, with its 95% percentile interval; **bold**: the interval excludes zero. The interval says how much the choice of test "
        "images moves a difference, not how much retraining does: set it beside the ± over seeds above.\n\n";
  md += "| Model | Contrast | ΔR@20 k=1 [95% CI] | ΔmR@20 k=1 [95% CI] |\n|---|---|---|---|\n";
  const ImpliedTriplets axiomsImplied = o.implied;
  struct Contrast {
    std::string name, baseVariant, treatVariant;
    PostLevel baseLevel, treatLevel;
  };
  const std::vector<Contrast> contrasts{
      {"constraints vs none (unmodified)", "unmodified", "unmodified", PostLevel::None, PostLevel::Constraints},
      {"axioms vs none (unmodified)", "unmodified", "unmodified", PostLevel::None, PostLevel::Axioms},
      {"constraints vs none (filtered + augmented)", "filtered+augmented", "filtered+augmented", PostLevel::None, PostLevel::Constraints},
      {"filtered vs unmodified (no post)", "unmodified", "filtered", PostLevel::None, PostLevel::None},
      {"filtered + augmented vs unmodified (no post)", "unmodified", "filtered+augmented", PostLevel::None, PostLevel::None},
      {"filtered + augmented vs unmodified (constraints)", "unmodified", "filtered+augmented", PostLevel::Constraints, PostLevel::Constraints},
      {"OG-SGG (filtered + augmented, constraints) vs baseline (unmodified, none)", "unmodified", "filtered+augmented", PostLevel::None,
       PostLevel::Constraints},
  };
  nlohmann::json boot = nlohmann::json::array();
  std::map<std::string, std::vector<std::string>> significant;  // arch -> contrasts whose R@20 interval excludes zero
  for (const std::string& arch : o.architectures) {
    for (const Contrast& c : contrasts) {
      const RowKey base{arch + " / " + c.baseVariant, c.baseLevel, c.baseLevel == PostLevel::Axioms ? axiomsImplied : ImpliedTriplets::Free};
      const RowKey treat{arch + " / " + c.treatVariant, c.treatLevel, c.treatLevel == PostLevel::Axioms ? axiomsImplied : ImpliedTriplets::Free};
      if (rows.find(base).empty() || rows.find(treat).empty()) continue;
      std::string cells;
      nlohmann::json entry{{"model", arch}, {"contrast", c.name}};
      for (auto [metric, name] : {std::pair{BootstrapMetric::Recall, "R@20"}, std::pair{BootstrapMetric::MeanRecall, "mR@20"}}) {
        auto a = rows.images(base, 1, 20, P), b = rows.images(treat, 1, 20, P);
        if (!a) return a.error();
        if (!b) return b.error();
        auto r = pairedBootstrap(*a, *b, metric, o.bootstrapResamples, o.bootstrapSeed);
        if (!r) return r.error();
        const std::string text = signedFmt(100 * r->difference) + " [" + fmt(100 * r->low) + ", " + fmt(100 * r->high) + "]";
        cells += " | " + (r->excludesZero() ? "**" + text + "**" : text);
        entry[name] = {{"difference", 100 * r->difference}, {"low", 100 * r->low}, {"high", 100 * r->high}, {"excludes_zero", r->excludesZero()}};
        if (metric == BootstrapMetric::Recall && r->excludesZero()) significant[arch].push_back(c.name + " (" + signedFmt(100 * r->difference) + ")");
      }
      md += "| " + arch + " | " + c.name + cells + " |\n";
      boot.push_back(std::move(entry));
    }
  }

  // Counting implied triplets towards K, or letting them in free.
  md += "\n## Implied triplets: counted towards K or free\n\n";
  for (const std::string& arch : o.architectures)
    for (const char* v : {"unmodified", "filtered+augmented"}) {
      const RowKey count{arch + " / " + v, PostLevel::Axioms, ImpliedTriplets::Count}, free{arch + " / " + v, PostLevel::Axioms, ImpliedTriplets::Free};
      if (rows.find(count).empty() || rows.find(free).empty()) continue;
      const double c = rows.value(count, 1, 20, &MetricValues::recall).mean, f = rows.value(free, 1, 20, &MetricValues::recall).mean;
      md += "- " + arch + " / " + v + ": R@20 k=1 at the axioms level is " + fmt(c) + " with implied triplets counted and " + fmt(f) + " with them free (" +
            signedFmt(f - c) + " points).\n";
    }
  md += "\nFree implied triplets are matched without taking one of the K places, so an image's R@K can exceed 100% when its "
        "annotation states both directions of a relation (a cup on top of a table and the table below it): the gap above is that "
        "flattery, not a better model.\n";

  // What the numbers show: the paper's comparisons, measured.
  md += "\n## What the numbers show\n\n";
  for (const std::string& arch : o.architectures) {
    auto r20 = [&](const std::string& v, PostLevel l) {
      return rows.value({arch + " / " + v, l, l == PostLevel::Axioms ? axiomsImplied : ImpliedTriplets::Free}, 1, 20, &MetricValues::recall).mean;
    };
    auto mr20 = [&](const std::string& v, PostLevel l) {
      return rows.value({arch + " / " + v, l, l == PostLevel::Axioms ? axiomsImplied : ImpliedTriplets::Free}, 1, 20, &MetricValues::meanRecall).mean;
    };
    if (rows.find({arch + " / unmodified", PostLevel::None, ImpliedTriplets::Free}).empty()) continue;
    const double base = r20("unmodified", PostLevel::None), ogsgg = r20("filtered+augmented", PostLevel::Constraints);
    const double baseM = mr20("unmodified", PostLevel::None), ogsggM = mr20("filtered+augmented", PostLevel::Constraints);
    md += "- **" + arch + "**: the baseline (unmodified source, no post-processing) reaches R@20 " + fmt(base) + " / mR@20 " + fmt(baseM) +
          "; OG-SGG (filtered + augmented, constraints) " + fmt(ogsgg) + " / " + fmt(ogsggM) + " (" + signedFmt(ogsgg - base) + " / " +
          signedFmt(ogsggM - baseM) + "). Post-processing alone on the unmodified set: " + signedFmt(r20("unmodified", PostLevel::Constraints) - base) +
          " (constraints), " + signedFmt(r20("unmodified", PostLevel::Axioms) - base) + " (axioms, implied " +
          (axiomsImplied == ImpliedTriplets::Count ? "counted" : axiomsImplied == ImpliedTriplets::Free ? "free" : "left out") + "). Filtering alone: " +
          signedFmt(r20("filtered", PostLevel::None) - base) + "; augmentation on top: " +
          signedFmt(r20("filtered+augmented", PostLevel::None) - r20("filtered", PostLevel::None)) + ". ";
    const auto& sig = significant[arch];
    if (sig.empty()) {
      md += "No R@20 difference is larger than the test images' spread explains.\n";
    } else {
      md += "R@20 differences the bootstrap supports: ";
      for (size_t i = 0; i < sig.size(); ++i) md += (i ? "; " : "") + sig[i];
      md += ".\n";
    }
  }
  md += "\nEvery number: `results.csv`, `results.json` (with the bootstrap intervals); loss curves: `loss-*.png`; graphs of a few test "
        "images: [qualitative.md](qualitative.md).\n";
  out.markdown = md;
  out.json = nlohmann::json{{"rows", json}, {"bootstrap", boot}, {"seconds", in.seconds}}.dump(1);
  return out;
}

}  // namespace ogsgg
