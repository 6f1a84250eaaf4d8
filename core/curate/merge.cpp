// Several annotators' annotations merged into one dataset (agreement.h): per image, the object groups a policy keeps
// (union: any annotator drew it; intersection: every annotator of the image; majority: more than half of them), each
// as the mean of its boxes with the class most of them gave (a tie: the first annotator's); then the triplets on kept
// groups that the policy keeps, counting an annotator for a triplet when their triplets imply it, and of the kept ones
// only those the others do not already imply (one statement of a fact, not "on" beside "sitting on" or both "cup on
// table" and "table under cup"). Every difference is listed with what each annotator said and what was decided.

#include <algorithm>
#include <map>

#include "core/curate/agreement.h"
#include "core/curate/annotator_groups.h"

namespace ogsgg {

namespace {

bool passes(MergePolicy policy, size_t support, size_t annotators) {
  switch (policy) {
    case MergePolicy::Union: return support >= 1;
    case MergePolicy::Intersection: return support == annotators;
    case MergePolicy::Majority: return 2 * support > annotators;
  }
  return false;
}

struct MergedImage {
  SceneGraph image;
  std::vector<MergeConflict> conflicts;
};

MergedImage mergeImage(const JointAnnotations& j, size_t index, const PredicateAxioms& axioms, MergePolicy policy, const AgreementOptions& o) {
  const std::vector<const SceneGraph*>& by = j.byImage[index];
  std::vector<size_t> present;
  for (size_t k = 0; k < by.size(); ++k)
    if (by[k]) present.push_back(k);
  std::vector<const SceneGraph*> images;
  for (size_t k : present) images.push_back(by[k]);
  const size_t m = present.size();
  MergedImage out;
  out.image.id = j.imageIds[index];
  out.image.width = images[0]->width;
  out.image.height = images[0]->height;
  out.image.tags = images[0]->tags;
  if (m < by.size()) {  // not every annotator annotated it: said, with what was done
    std::vector<std::string> said;
    for (size_t k = 0; k < by.size(); ++k) said.push_back(j.names[k] + ": " + (by[k] ? "annotated" : "—"));
    out.conflicts.push_back({out.image.id, "image", "", "", "", said,
                             m == 1 ? "kept as " + j.names[present[0]] + "'s, the only annotation of it" : "merged from the " + std::to_string(m) + " who annotated it"});
  }
  const ObjectGroups groups = groupObjects(images, o.iou, o.classAware);
  // Kept groups become the merged objects.
  std::vector<int> mergedOf(groups.member.size(), -1);
  for (size_t g = 0; g < groups.member.size(); ++g) {
    if (!passes(policy, groups.members(g), m)) continue;
    std::map<int, std::pair<size_t, size_t>> votes;  // class -> (count, first annotator giving it)
    for (size_t i = 0; i < m; ++i)
      if (const int obj = groups.member[g][i]; obj >= 0) {
        auto& v = votes.try_emplace(images[i]->objects[static_cast<size_t>(obj)].cls, std::pair<size_t, size_t>{0, i}).first->second;
        ++v.first;
      }
    int cls = -1;
    std::pair<size_t, size_t> best{0, 0};
    for (const auto& [c, v] : votes)
      if (cls < 0 || v.first > best.first || (v.first == best.first && v.second < best.second)) cls = c, best = v;
    mergedOf[g] = static_cast<int>(out.image.objects.size());
    out.image.objects.push_back({cls, groups.meanBox(g, images), std::nullopt});
  }
  auto label = [&](size_t g) {
    if (mergedOf[g] >= 0) return objectLabel(j.classes, out.image, mergedOf[g]);
    for (size_t i = 0; i < m; ++i)
      if (const int obj = groups.member[g][i]; obj >= 0) return objectLabel(j.classes, *images[i], obj) + " of " + j.names[present[i]];
    return std::string("?");
  };
  auto classSaid = [&](size_t g, size_t i) {
    const int obj = groups.member[g][i];
    return obj < 0 ? std::string("—") : j.classes.name(images[i]->objects[static_cast<size_t>(obj)].cls);
  };
  for (size_t g = 0; g < groups.member.size(); ++g) {
    std::vector<std::string> said;
    for (size_t i = 0; i < m; ++i) said.push_back(j.names[present[i]] + ": " + classSaid(g, i));
    bool classesDiffer = false;
    std::string first;
    for (size_t i = 0; i < m && first.empty(); ++i)
      if (groups.member[g][i] >= 0) first = classSaid(g, i);
    for (size_t i = 0; i < m; ++i)
      if (groups.member[g][i] >= 0 && classSaid(g, i) != first) classesDiffer = true;
    if (groups.members(g) < m) out.conflicts.push_back({out.image.id, "box", label(g), "", "", said, mergedOf[g] >= 0 ? "kept" : "dropped"});
    else if (classesDiffer && mergedOf[g] >= 0)
      out.conflicts.push_back({out.image.id, "class", label(g), "", "", said, "class " + j.classes.name(out.image.objects[static_cast<size_t>(mergedOf[g])].cls)});
  }
  // Triplets: every annotator's own, in the order they give them; support counts the annotators whose triplets imply it.
  std::vector<Statements> literal, implied;
  for (size_t i = 0; i < m; ++i) {
    literal.push_back(groupStatements(groups, i, *images[i]));
    implied.push_back(axioms.close(literal.back()));
  }
  std::vector<Triplet> candidates;
  Statements seen;
  for (size_t i = 0; i < m; ++i)
    for (const Triplet& t : images[i]->triplets) {
      const Triplet u{groups.groupOf[i][static_cast<size_t>(t.s)], t.p, groups.groupOf[i][static_cast<size_t>(t.o)]};
      if (seen.insert(u).second) candidates.push_back(u);
    }
  std::vector<size_t> support(candidates.size(), 0);
  for (size_t c = 0; c < candidates.size(); ++c)
    for (size_t i = 0; i < m; ++i) support[c] += implied[i].count(candidates[c]);
  std::vector<size_t> order(candidates.size());
  for (size_t c = 0; c < order.size(); ++c) order[c] = c;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return support[a] > support[b]; });
  std::vector<size_t> kept;
  for (size_t c : order) {
    const Triplet& t = candidates[c];
    if (mergedOf[static_cast<size_t>(t.s)] >= 0 && mergedOf[static_cast<size_t>(t.o)] >= 0 && passes(policy, support[c], m)) kept.push_back(c);
  }
  // One statement of each fact: from the least supported up, drop a kept triplet another kept one implies (a set
  // implies what one of its members implies: every axiom used derives from one statement).
  std::vector<bool> redundant(candidates.size(), false);
  std::vector<Statements> implies(candidates.size());
  for (size_t c : kept) implies[c] = axioms.close(candidates[c]);
  for (auto it = kept.rbegin(); it != kept.rend(); ++it)
    for (size_t c : kept)
      if (c != *it && !redundant[c] && implies[c].count(candidates[*it])) {
        redundant[*it] = true;
        break;
      }
  std::vector<bool> isKept(candidates.size(), false);
  for (size_t c : kept)
    if (!redundant[c]) isKept[c] = true;
  for (size_t c = 0; c < candidates.size(); ++c) {
    const Triplet& t = candidates[c];
    if (isKept[c]) out.image.addTriplet({mergedOf[static_cast<size_t>(t.s)], t.p, mergedOf[static_cast<size_t>(t.o)]});
    if (support[c] == m) continue;
    std::vector<std::string> said;
    for (size_t i = 0; i < m; ++i) {
      const bool boxes = groups.member[static_cast<size_t>(t.s)][i] >= 0 && groups.member[static_cast<size_t>(t.o)][i] >= 0;
      said.push_back(j.names[present[i]] + ": " + (literal[i].count(t) ? "stated" : implied[i].count(t) ? "implied" : boxes ? "not stated" : "no box"));
    }
    const bool keptFact = isKept[c] || (std::find(kept.begin(), kept.end(), c) != kept.end());
    out.conflicts.push_back({out.image.id, "triplet", label(static_cast<size_t>(t.s)), label(static_cast<size_t>(t.o)), j.predicates.name(t.p), said,
                             isKept[c] ? "kept" : keptFact ? "kept as implied by another kept triplet" : "dropped"});
  }
  return out;
}

}  // namespace

Result<MergeResult> mergeJoined(const JointAnnotations& j, const PredicateAxioms& axioms, MergePolicy policy, const AgreementOptions& options) {
  std::vector<MergedImage> parts(j.imageIds.size());
  if (!parallelFor(parts.size(), options.run, [&](size_t i) { parts[i] = mergeImage(j, i, axioms, policy, options); })) return cancelledError("merge");
  MergeResult r;
  r.merged.classes = j.classes;
  r.merged.predicates = j.predicates;
  for (MergedImage& p : parts) {
    r.merged.images.push_back(std::move(p.image));
    std::move(p.conflicts.begin(), p.conflicts.end(), std::back_inserter(r.conflicts));
  }
  return r;
}

Result<MergeResult> mergeAnnotations(const std::vector<AnnotatorDataset>& annotators, const Ontology& ontology, MergePolicy policy,
                                     const AgreementOptions& options) {
  auto joined = joinAnnotations(annotators);
  if (!joined) return joined.error();
  return mergeJoined(*joined, PredicateAxioms(ontology, joined->classes, joined->predicates, options.semantics), policy, options);
}

}  // namespace ogsgg
