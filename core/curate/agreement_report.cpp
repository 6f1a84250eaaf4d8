#include "core/curate/agreement_report.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "core/curate/report_text.h"
#include "core/util/atomic_file.h"

namespace ogsgg {

using report::csvField;
using report::fixed3;
using report::markdownCell;

std::string agreementMarkdown(const AgreementReport& r, size_t worstImages) {
  std::string names;
  for (const std::string& n : r.annotators) names += (names.empty() ? "" : ", ") + n;
  std::string out = "# Agreement of " + std::to_string(r.annotators.size()) + " annotators (" + markdownCell(names) + ")\n\n" +
                    std::to_string(r.images) + " images annotated by at least two" +
                    (r.single ? ", " + std::to_string(r.single) + " by one only (left out)" : std::string()) + "; boxes matched at IoU ≥ " +
                    fixed3(r.iou) + (r.classAware ? ", same class only" : "") + ".\n\n";
  out += "| measure | value |\n|---|---:|\n";
  out += "| class agreement (" + r.classKappaName + "'s κ, " + std::to_string(r.classKappaItems) + " boxes) | " + fixed3(r.classKappa) + " |\n";
  out += "| Krippendorff's α, triplets (literal) | " + fixed3(r.alpha) + " |\n";
  out += "| Krippendorff's α, triplets (implied-aware) | " + fixed3(r.impliedAlpha) + " |\n";
  out += "| Krippendorff's α, triplets (graded by ontology distance) | " + fixed3(r.gradedAlpha) + " |\n";
  out += "| candidate triplet units | " + std::to_string(r.units) + " |\n";
  out += "\n## Pairs of annotators\n\n| A | B | images | box F1 | mean IoU | class κ | triplet F1 | implied-aware F1 |\n|---|---|---:|---:|---:|---:|---:|---:|\n";
  for (const PairAgreement& p : r.pairs)
    out += "| " + markdownCell(r.annotators[static_cast<size_t>(p.a)]) + " | " + markdownCell(r.annotators[static_cast<size_t>(p.b)]) + " | " +
           std::to_string(p.images) + " | " + fixed3(p.boxF1) + " | " + fixed3(p.meanIou) + " | " + fixed3(p.classKappa) + " | " + fixed3(p.tripletF1) +
           " | " + fixed3(p.impliedTripletF1) + " |\n";
  out += "\n## Each annotator against the majority of all\n\n| annotator | images | boxes | triplets | box F1 | triplet F1 (implied-aware) |\n"
         "|---|---:|---:|---:|---:|---:|\n";
  for (const AnnotatorRating& a : r.perAnnotator)
    out += "| " + markdownCell(a.annotator) + " | " + std::to_string(a.images) + " | " + std::to_string(a.boxes) + " | " + std::to_string(a.triplets) +
           " | " + fixed3(a.boxF1) + " | " + fixed3(a.tripletF1) + " |\n";
  out += "\n## Per predicate\n\n| predicate | units | α (implied-aware) |";
  for (const std::string& n : r.annotators) out += " " + markdownCell(n) + " |";
  out += "\n|---|---:|---:|";
  for (size_t i = 0; i < r.annotators.size(); ++i) out += "---:|";
  out += "\n";
  for (const PredicateAgreement& p : r.perPredicate) {
    out += "| " + markdownCell(p.predicate) + " | " + std::to_string(p.units) + " | " + fixed3(p.alpha) + " |";
    for (size_t n : p.stated) out += " " + std::to_string(n) + " |";
    out += "\n";
  }
  std::vector<const ImageAgreement*> worst;
  for (const ImageAgreement& i : r.perImage) worst.push_back(&i);
  std::stable_sort(worst.begin(), worst.end(), [](const ImageAgreement* a, const ImageAgreement* b) { return a->score < b->score; });
  if (worst.size() > worstImages) worst.resize(worstImages);
  out += "\n## Images they agree on least\n\n| image | annotators | box F1 | triplet F1 | differences |\n|---|---:|---:|---:|---:|\n";
  for (const ImageAgreement* i : worst)
    out += "| " + markdownCell(i->image) + " | " + std::to_string(i->annotators) + " | " + fixed3(i->boxF1) + " | " + fixed3(i->tripletF1) + " | " +
           std::to_string(i->differences) + " |\n";
  return out;
}

std::string agreementJson(const AgreementReport& r) {
  nlohmann::json j;
  j["annotators"] = r.annotators;
  j["images"] = r.images;
  j["single_annotator_images"] = r.single;
  j["iou"] = r.iou;
  j["class_aware"] = r.classAware;
  j["class_kappa"] = {{"kind", r.classKappaName}, {"value", r.classKappa}, {"boxes", r.classKappaItems}};
  j["alpha"] = {{"literal", r.alpha}, {"implied", r.impliedAlpha}, {"graded", r.gradedAlpha}, {"units", r.units}};
  nlohmann::json pairs = nlohmann::json::array();
  for (const PairAgreement& p : r.pairs)
    pairs.push_back({{"a", r.annotators[static_cast<size_t>(p.a)]}, {"b", r.annotators[static_cast<size_t>(p.b)]}, {"images", p.images},
                     {"boxes_a", p.boxesA}, {"boxes_b", p.boxesB}, {"matched", p.matched}, {"box_f1", p.boxF1}, {"mean_iou", p.meanIou},
                     {"class_kappa", p.classKappa}, {"triplets_a", p.tripletsA}, {"triplets_b", p.tripletsB}, {"agreed_a", p.agreedA},
                     {"agreed_b", p.agreedB}, {"implied_agreed_a", p.impliedAgreedA}, {"implied_agreed_b", p.impliedAgreedB},
                     {"triplet_f1", p.tripletF1}, {"implied_triplet_f1", p.impliedTripletF1}});
  j["pairs"] = std::move(pairs);
  nlohmann::json annotators = nlohmann::json::array();
  for (const AnnotatorRating& a : r.perAnnotator)
    annotators.push_back({{"annotator", a.annotator}, {"images", a.images}, {"boxes", a.boxes}, {"triplets", a.triplets}, {"box_f1", a.boxF1},
                          {"triplet_f1", a.tripletF1}});
  j["per_annotator"] = std::move(annotators);
  nlohmann::json predicates = nlohmann::json::array();
  for (const PredicateAgreement& p : r.perPredicate)
    predicates.push_back({{"predicate", p.predicate}, {"units", p.units}, {"alpha", p.alpha}, {"stated", p.stated}});
  j["per_predicate"] = std::move(predicates);
  // One image a line: a set of thousands stays readable.
  std::string text = j.dump(1);
  text.erase(text.find_last_of('}'));
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  text += ",\n \"per_image\": [";
  for (size_t k = 0; k < r.perImage.size(); ++k) {
    const ImageAgreement& i = r.perImage[k];
    text += (k ? ",\n  " : "\n  ") + nlohmann::json{{"image", i.image}, {"annotators", i.annotators}, {"box_f1", i.boxF1}, {"triplet_f1", i.tripletF1},
                                                      {"score", i.score}, {"differences", i.differences}}.dump();
  }
  text += r.perImage.empty() ? "]\n}\n" : "\n ]\n}\n";
  return text;
}

std::string agreementCsv(const AgreementReport& r) {
  std::string out = "image,annotators,box_f1,triplet_f1,score,differences\n";
  for (const ImageAgreement& i : r.perImage)
    out += csvField(i.image) + "," + std::to_string(i.annotators) + "," + fixed3(i.boxF1) + "," + fixed3(i.tripletF1) + "," + fixed3(i.score) + "," +
           std::to_string(i.differences) + "\n";
  return out;
}

namespace {

Status writeByExtension(const std::string& path, const std::string& md, const std::string& json, const std::string& csv, const char* what) {
  const std::string* text = path.ends_with(".md") ? &md : path.ends_with(".json") ? &json : path.ends_with(".csv") ? &csv : nullptr;
  if (!text) return makeFileError(path, std::string("is not a .md, .json or .csv name: ") + what + " are written as one of those");
  return writeFileAtomic(path, *text);
}

}  // namespace

Status writeAgreement(const AgreementReport& r, const std::string& path) {
  return writeByExtension(path, agreementMarkdown(r), agreementJson(r), agreementCsv(r), "agreement reports");
}

std::string conflictsMarkdown(const std::vector<MergeConflict>& conflicts, MergePolicy policy, size_t show) {
  std::string out = "# Merge (" + std::string(mergePolicyName(policy)) + "): " + std::to_string(conflicts.size()) + " differences\n\n";
  if (conflicts.empty()) return out;
  out += "| image | what | subject | predicate | object | said | decided |\n|---|---|---|---|---|---|---|\n";
  size_t n = 0;
  for (const MergeConflict& c : conflicts) {
    if (show && n++ >= show) break;
    std::string said;
    for (const std::string& s : c.said) said += (said.empty() ? "" : "; ") + s;
    out += "| " + markdownCell(c.image) + " | " + c.what + " | " + markdownCell(c.subject) + " | " + markdownCell(c.predicate) + " | " +
           markdownCell(c.object) + " | " + markdownCell(said) + " | " + markdownCell(c.decision) + " |\n";
  }
  if (show && conflicts.size() > show) out += "\n(" + std::to_string(conflicts.size() - show) + " more: write them with --conflicts FILE)\n";
  return out;
}

std::string conflictsJson(const std::vector<MergeConflict>& conflicts, MergePolicy policy) {
  std::string out = "{\n \"policy\": \"" + std::string(mergePolicyName(policy)) + "\",\n \"conflicts\": [";
  for (size_t k = 0; k < conflicts.size(); ++k) {
    const MergeConflict& c = conflicts[k];
    nlohmann::json j{{"image", c.image}, {"what", c.what}, {"subject", c.subject}, {"said", c.said}, {"decision", c.decision}};
    if (c.what == "triplet") j["predicate"] = c.predicate, j["object"] = c.object;
    out += (k ? ",\n  " : "\n  ") + j.dump();
  }
  return out + (conflicts.empty() ? "]\n}\n" : "\n ]\n}\n");
}

std::string conflictsCsv(const std::vector<MergeConflict>& conflicts) {
  std::string out = "image,what,subject,predicate,object,said,decision\n";
  for (const MergeConflict& c : conflicts) {
    std::string said;
    for (const std::string& s : c.said) said += (said.empty() ? "" : "; ") + s;
    out += csvField(c.image) + "," + c.what + "," + csvField(c.subject) + "," + csvField(c.predicate) + "," + csvField(c.object) + "," + csvField(said) +
           "," + csvField(c.decision) + "\n";
  }
  return out;
}

Status writeConflicts(const std::vector<MergeConflict>& conflicts, MergePolicy policy, const std::string& path) {
  return writeByExtension(path, conflictsMarkdown(conflicts, policy), conflictsJson(conflicts, policy), conflictsCsv(conflicts), "merge conflicts");
}

}  // namespace ogsgg
