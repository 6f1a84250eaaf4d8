#include "core/curate/review_report.h"

#include <cstdio>
#include <map>

#include <nlohmann/json.hpp>

#include "core/curate/report_text.h"
#include "core/util/atomic_file.h"
#include "core/util/text.h"

namespace ogsgg {

namespace {

using report::csvField;
std::string percent(double v) { return report::fixed3(v); }

std::string tripletText(const Dataset& ds, const SceneGraph& g, const Triplet& t) {
  return objectLabel(ds.classes, g, t.s) + " " + ds.predicates.name(t.p) + " " + objectLabel(ds.classes, g, t.o);
}

}  // namespace

std::string fixText(const Dataset& ds, const SceneGraph& g, const FindingFix& fix) {
  switch (fix.kind) {
    case FindingFix::Kind::None: return "";
    case FindingFix::Kind::SetPredicate: return "make it " + tripletText(ds, g, fix.triplet);
    case FindingFix::Kind::Reverse: return "reverse it: " + tripletText(ds, g, fix.triplet);
    case FindingFix::Kind::AddTriplet: return "add " + tripletText(ds, g, fix.triplet);
    case FindingFix::Kind::DeleteObject: return "delete " + objectLabel(ds.classes, g, fix.object);
    case FindingFix::Kind::SetClass: return "make " + objectLabel(ds.classes, g, fix.object) + " a " + fix.className;
  }
  return "";
}

std::string reviewJson(const ReviewReport& r, const Dataset& ds) {
  // One image and one finding a line: a review of thousands of images stays readable and diffable, and is written
  // without building the whole document first.
  nlohmann::json counts = nlohmann::json::object();
  for (FindingKind k : kAllFindingKinds) counts[findingKindName(k)] = 0;
  for (const Finding& f : r.findings) counts[findingKindName(f.kind)] = counts[findingKindName(f.kind)].get<size_t>() + 1;
  std::string out = "{\n \"model\": " + nlohmann::json(r.withModel).dump() + ",\n \"proposals\": " + nlohmann::json(r.withProposals).dump() +
                    ",\n \"counts\": " + counts.dump() + ",\n \"images\": [";
  for (size_t k = 0; k < r.images.size(); ++k) {
    const ImageReview& i = r.images[k];
    out += (k ? ",\n  " : "\n  ") + nlohmann::json{{"image", ds.images[i.image].id}, {"score", i.score}, {"findings", i.findings}}.dump();
  }
  out += r.images.empty() ? "],\n \"findings\": [" : "\n ],\n \"findings\": [";
  for (size_t k = 0; k < r.findings.size(); ++k) {
    const Finding& f = r.findings[k];
    const SceneGraph& g = ds.images[f.image];
    nlohmann::json j{{"kind", findingKindName(f.kind)}, {"image", g.id}, {"objects", f.objects}, {"score", f.score}, {"evidence", f.evidence}};
    if (f.triplet) j["triplet"] = {f.triplet->s, ds.predicates.name(f.triplet->p), f.triplet->o};
    nlohmann::json fix{{"kind", fixKindName(f.fix.kind)}};
    if (f.fix.triplet.p >= 0) fix["triplet"] = {f.fix.triplet.s, ds.predicates.name(f.fix.triplet.p), f.fix.triplet.o};
    if (f.fix.object >= 0) fix["object"] = f.fix.object;
    if (!f.fix.className.empty()) fix["class"] = f.fix.className;
    if (f.fix.kind != FindingFix::Kind::None) fix["text"] = fixText(ds, g, f.fix);
    j["fix"] = std::move(fix);
    out += (k ? ",\n  " : "\n  ") + j.dump();
  }
  out += r.findings.empty() ? "]\n}\n" : "\n ]\n}\n";
  return out;
}

std::string reviewCsv(const ReviewReport& r, const Dataset& ds) {
  std::string out = "rank,kind,image,score,objects,triplet,evidence,fix\n";
  size_t rank = 0;
  for (const Finding& f : r.findings) {
    const SceneGraph& g = ds.images[f.image];
    std::string objects;
    for (int k : f.objects) {
      if (!objects.empty()) objects += ' ';
      objects += std::to_string(k);
    }
    out += std::to_string(++rank) + "," + findingKindName(f.kind) + "," + csvField(g.id) + "," + percent(f.score) + "," + objects + "," +
           csvField(f.triplet ? tripletText(ds, g, *f.triplet) : "") + "," + csvField(f.evidence) + "," + csvField(fixText(ds, g, f.fix)) + "\n";
  }
  return out;
}

std::string reviewMarkdown(const ReviewReport& r, const Dataset& ds, size_t limit) {
  std::map<FindingKind, size_t> counts;
  for (const Finding& f : r.findings) ++counts[f.kind];
  std::string out = "# Review: " + std::to_string(r.findings.size()) + " findings in " + std::to_string(ds.images.size()) + " images" +
                    (r.withModel ? "" : " (no model: violations, expected relations, duplicate boxes only)") + "\n\n| kind | findings |\n|---|---:|\n";
  for (FindingKind k : kAllFindingKinds) out += std::string("| ") + findingKindName(k) + " | " + std::to_string(counts[k]) + " |\n";
  out += "\n## Images to look at first\n\n| image | score | findings |\n|---|---:|---:|\n";
  size_t shown = 0;
  for (const ImageReview& i : r.images) {
    if (i.findings == 0 || ++shown > 20) break;
    out += "| " + ds.images[i.image].id + " | " + percent(i.score) + " | " + std::to_string(i.findings) + " |\n";
  }
  out += "\n## Findings, best first\n\n| # | kind | image | score | evidence | fix |\n|---:|---|---|---:|---|---|\n";
  size_t rank = 0;
  for (const Finding& f : r.findings) {
    if (limit && rank >= limit) break;
    const SceneGraph& g = ds.images[f.image];
    const auto cell = report::markdownCell;
    out += "| " + std::to_string(++rank) + " | " + findingKindName(f.kind) + " | " + cell(g.id) + " | " + percent(f.score) + " | " + cell(f.evidence) +
           " | " + cell(fixText(ds, g, f.fix)) + " |\n";
  }
  if (limit && r.findings.size() > limit) out += "\n(" + std::to_string(r.findings.size() - limit) + " more in the JSON or CSV output)\n";
  return out;
}

Status writeReview(const ReviewReport& report, const Dataset& dataset, const std::string& path) {
  const std::string text = path.ends_with(".json")  ? reviewJson(report, dataset)
                           : path.ends_with(".csv") ? reviewCsv(report, dataset)
                                                    : reviewMarkdown(report, dataset, 0);
  return writeFileAtomic(path, text);
}

}  // namespace ogsgg
