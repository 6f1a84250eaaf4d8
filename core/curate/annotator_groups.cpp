#include "core/curate/annotator_groups.h"

#include <algorithm>
#include <unordered_map>

#include "core/curate/box_matching.h"
#include "core/curate/vocabulary_axioms.h"
#include "core/eval/detection_recall.h"

namespace ogsgg {

Result<JointAnnotations> joinAnnotations(const std::vector<AnnotatorDataset>& annotators) {
  if (annotators.size() < 2) return makeError("agreement needs the annotations of at least two annotators");
  JointAnnotations j;
  std::unordered_map<std::string, size_t> imageIndex;
  for (const AnnotatorDataset& a : annotators) {
    if (std::find(j.names.begin(), j.names.end(), a.annotator) != j.names.end())
      return makeError("annotator \"" + a.annotator + "\" is given twice");
    j.names.push_back(a.annotator);
    std::vector<int> cls, pred;
    for (const std::string& n : a.dataset.classes.names()) cls.push_back(j.classes.add(n));
    for (const std::string& n : a.dataset.predicates.names()) pred.push_back(j.predicates.add(n));
    Dataset d;
    d.images = a.dataset.images;
    for (SceneGraph& g : d.images) {
      for (SceneObject& o : g.objects) o.cls = cls.at(static_cast<size_t>(o.cls));
      for (Triplet& t : g.triplets) t.p = pred.at(static_cast<size_t>(t.p));
    }
    j.datasets.push_back(std::move(d));
  }
  for (Dataset& d : j.datasets) d.classes = j.classes, d.predicates = j.predicates;
  for (size_t k = 0; k < j.datasets.size(); ++k) {
    std::unordered_map<std::string, int> seen;
    for (const SceneGraph& g : j.datasets[k].images) {
      if (seen[g.id]++) return makeError("annotator \"" + j.names[k] + "\" has image " + g.id + " twice");
      auto [it, fresh] = imageIndex.emplace(g.id, j.imageIds.size());
      if (fresh) {
        j.imageIds.push_back(g.id);
        j.byImage.emplace_back(annotators.size(), nullptr);
      }
      j.byImage[it->second][k] = &g;
    }
  }
  return j;
}

PredicateAxioms::PredicateAxioms(const Ontology& ontology, const Vocabulary& classes, const Vocabulary& predicates, Semantics semantics)
    : m_vocabulary(ontology, classes, predicates, semantics) {
  const VocabularyAxioms& v = m_vocabulary;
  const int P = predicates.size();
  m_restated.resize(static_cast<size_t>(P));
  m_ancestors.resize(static_cast<size_t>(P));
  for (int p = 0; p < P; ++p) {
    m_restated[static_cast<size_t>(p)] = v.restated(p);
    const int prop = v.binding.ontologyProperty(p);
    if (prop < 0) continue;
    std::vector<int> stack{prop}, seen{prop};
    while (!stack.empty()) {
      const int q = stack.back();
      stack.pop_back();
      for (int up : ontology.property(q).superProperties) {
        if (std::find(seen.begin(), seen.end(), up) != seen.end()) continue;
        seen.push_back(up);
        stack.push_back(up);
        const int vp = v.binding.predicateOf.at(static_cast<size_t>(up));
        if (vp >= 0 && vp != p) m_ancestors[static_cast<size_t>(p)].push_back(vp);
      }
    }
    std::sort(m_ancestors[static_cast<size_t>(p)].begin(), m_ancestors[static_cast<size_t>(p)].end());
  }
  // Each predicate's forms: the closure of (0, p, 1) under the two rules, to a fixed point.
  m_forms.resize(static_cast<size_t>(P));
  for (int p = 0; p < P; ++p) {
    std::vector<std::pair<int, bool>> forms{{p, false}}, todo{{p, false}};
    auto add = [&](std::pair<int, bool> f) {
      if (std::find(forms.begin(), forms.end(), f) == forms.end()) forms.push_back(f), todo.push_back(f);
    };
    while (!todo.empty()) {
      const auto [q, swapped] = todo.back();
      todo.pop_back();
      if (const int r = m_restated[static_cast<size_t>(q)]; r >= 0) add({r, !swapped});
      for (int up : m_ancestors[static_cast<size_t>(q)]) add({up, swapped});
    }
    m_forms[static_cast<size_t>(p)] = std::move(forms);
  }
}

Statements PredicateAxioms::close(const Statements& s) const {
  std::vector<Triplet> all;
  for (const Triplet& t : s) {
    if (t.p < 0 || static_cast<size_t>(t.p) >= m_forms.size()) {
      all.push_back(t);
      continue;
    }
    for (const auto& [q, swapped] : m_forms[static_cast<size_t>(t.p)]) all.push_back(swapped ? Triplet{t.o, q, t.s} : Triplet{t.s, q, t.o});
  }
  Statements out;
  out.insert(all.begin(), all.end());
  return out;
}

Statements PredicateAxioms::close(const Triplet& t) const {
  Statements one;
  one.insert(t);
  return close(one);
}

double PredicateAxioms::distance(int p, int q) const {
  if (p == q) return 0;
  const int P = static_cast<int>(m_ancestors.size());
  if (p < 0 || q < 0 || p >= P || q >= P) return 1;
  const auto& ap = m_ancestors[static_cast<size_t>(p)];
  const auto& aq = m_ancestors[static_cast<size_t>(q)];
  return std::binary_search(ap.begin(), ap.end(), q) || std::binary_search(aq.begin(), aq.end(), p) ? 0.5 : 1.0;
}

void PairCounts::add(const PairCounts& o) {
  boxesA += o.boxesA, boxesB += o.boxesB, matched += o.matched, iouSum += o.iouSum;
  classes.insert(classes.end(), o.classes.begin(), o.classes.end());
  tripletsA += o.tripletsA, tripletsB += o.tripletsB, agreedA += o.agreedA, agreedB += o.agreedB, impliedA += o.impliedA, impliedB += o.impliedB;
}

double PairCounts::boxF1() const { return boxesA + boxesB == 0 ? 1.0 : 2.0 * static_cast<double>(matched) / static_cast<double>(boxesA + boxesB); }

double PairCounts::tripletF1(bool implied) const {
  if (tripletsA + tripletsB == 0) return 1;
  // A's triplets the other states (recall of B against A) and B's triplets A states (precision of B).
  const double r = tripletsA ? static_cast<double>(implied ? impliedA : agreedA) / static_cast<double>(tripletsA) : 0;
  const double p = tripletsB ? static_cast<double>(implied ? impliedB : agreedB) / static_cast<double>(tripletsB) : 0;
  return p + r > 0 ? 2 * p * r / (p + r) : 0.0;
}

PairCounts comparePair(const SceneGraph& a, const SceneGraph& b, const PredicateAxioms& axioms, double iou, bool classAware) {
  PairCounts c;
  c.boxesA = a.objects.size();
  c.boxesB = b.objects.size();
  const std::vector<BoxMatch> m = matchBoxes(a.objects, b.objects, iou, classAware);
  c.matched = m.size();
  std::vector<int> bToA(b.objects.size(), -1), aToB(a.objects.size(), -1);
  for (const BoxMatch& x : m) c.iouSum += x.iou, bToA[static_cast<size_t>(x.b)] = x.a, aToB[static_cast<size_t>(x.a)] = x.b;
  for (const BoxMatch& x : classAware ? matchBoxes(a.objects, b.objects, iou, false) : m)
    c.classes.emplace_back(a.objects[static_cast<size_t>(x.a)].cls, b.objects[static_cast<size_t>(x.b)].cls);
  // Both sides' statements on A's objects (B's through the matching; a triplet of an unmatched box has no counterpart).
  Statements la, lb;
  for (const Triplet& t : a.triplets) la.insert(t);
  for (const Triplet& t : b.triplets) {
    const int s = bToA[static_cast<size_t>(t.s)], o = bToA[static_cast<size_t>(t.o)];
    if (s >= 0 && o >= 0) lb.insert({s, t.p, o});
  }
  const Statements ia = axioms.close(la), ib = axioms.close(lb);
  c.tripletsA = la.size();
  Statements bOwn;
  for (const Triplet& t : b.triplets) bOwn.insert(t);
  c.tripletsB = bOwn.size();
  for (const Triplet& t : la) c.agreedA += lb.count(t), c.impliedA += ib.count(t);
  for (const Triplet& t : bOwn) {
    const int s = bToA[static_cast<size_t>(t.s)], o = bToA[static_cast<size_t>(t.o)];
    if (s < 0 || o < 0) continue;
    c.agreedB += la.count({s, t.p, o});
    c.impliedB += ia.count({s, t.p, o});
  }
  return c;
}

Box ObjectGroups::meanBox(size_t g, const std::vector<const SceneGraph*>& images) const {
  Box sum{0, 0, 0, 0};
  double n = 0;
  for (size_t k = 0; k < member[g].size(); ++k)
    if (const int o = member[g][k]; o >= 0) {
      const Box& b = images[k]->objects[static_cast<size_t>(o)].box;
      sum.x += b.x, sum.y += b.y, sum.w += b.w, sum.h += b.h, n += 1;
    }
  return n > 0 ? Box{sum.x / n, sum.y / n, sum.w / n, sum.h / n} : sum;
}

size_t ObjectGroups::members(size_t g) const {
  return static_cast<size_t>(std::count_if(member[g].begin(), member[g].end(), [](int o) { return o >= 0; }));
}

ObjectGroups groupObjects(const std::vector<const SceneGraph*>& images, double iou, bool classAware) {
  ObjectGroups g;
  const size_t K = images.size();
  g.groupOf.resize(K);
  std::vector<int> groupClass;  // the class of the group's first member
  for (size_t k = 0; k < K; ++k) {
    const SceneGraph& img = *images[k];
    g.groupOf[k].assign(img.objects.size(), -1);
    std::vector<SceneObject> reps;
    for (size_t i = 0; i < g.member.size(); ++i) reps.push_back({groupClass[i], g.meanBox(i, images), std::nullopt});
    for (const BoxMatch& m : matchBoxes(img.objects, reps, iou, classAware)) {
      g.member[static_cast<size_t>(m.b)][k] = m.a;
      g.groupOf[k][static_cast<size_t>(m.a)] = m.b;
    }
    for (size_t o = 0; o < img.objects.size(); ++o)
      if (g.groupOf[k][o] < 0) {
        g.groupOf[k][o] = static_cast<int>(g.member.size());
        g.member.emplace_back(K, -1);
        g.member.back()[k] = static_cast<int>(o);
        groupClass.push_back(img.objects[o].cls);
      }
  }
  return g;
}

Statements groupStatements(const ObjectGroups& groups, size_t k, const SceneGraph& image) {
  Statements s;
  for (const Triplet& t : image.triplets)
    s.insert({groups.groupOf[k][static_cast<size_t>(t.s)], t.p, groups.groupOf[k][static_cast<size_t>(t.o)]});
  return s;
}

}  // namespace ogsgg
