#include "core/curate/axiom_suggestions.h"

#include <algorithm>
#include <cstdio>
#include <array>
#include <map>
#include <set>

#include "core/ontology/constraint_tensor.h"
#include "core/ontology/reasoner.h"
#include "core/ontology/scene_binding.h"

namespace ogsgg {

const char* proposalKindName(AxiomProposal::Kind k) {
  switch (k) {
    case AxiomProposal::Kind::WidenDomain: return "widen-domain";
    case AxiomProposal::Kind::WidenRange: return "widen-range";
    case AxiomProposal::Kind::DropCharacteristic: return "drop-characteristic";
  }
  return "";
}

int lowestCommonAncestor(const Ontology& ontology, const std::vector<int>& classes) {
  if (classes.empty()) return -1;
  int best = -1;
  size_t bestDepth = 0;
  for (int c = 0; c < ontology.classCount(); ++c) {
    if (!std::all_of(classes.begin(), classes.end(), [&](int x) { return x >= 0 && ontology.isSubClassOf(x, c); })) continue;
    size_t depth = 0;  // its ancestors: the more, the lower it is
    for (int a = 0; a < ontology.classCount(); ++a) depth += a != c && ontology.isSubClassOf(c, a);
    if (best < 0 || depth > bestDepth) best = c, bestDepth = depth;
  }
  return best;
}

namespace {

/** The named classes of a domain or range expression (a class, or a union of classes); empty for anything else. */
std::vector<int> namedClasses(const Ontology& o, ExprId e) {
  const ClassExpression& x = o.expr(e);
  if (x.kind == ClassExpression::Kind::Named) return {x.cls};
  std::vector<int> out;
  if (x.kind != ClassExpression::Kind::Union) return out;
  for (ExprId op : x.operands) {
    const ClassExpression& y = o.expr(op);
    if (y.kind != ClassExpression::Kind::Named) return {};
    out.push_back(y.cls);
  }
  return out;
}

struct Evidence {
  std::set<std::pair<size_t, int>> triplets;  // (image, triplet index): counted once
  std::set<int> classes;                      // Widen: the classes at the refused end
  std::set<size_t> images;
};

}  // namespace

std::vector<AxiomProposal> suggestAxiomChanges(const Dataset& dataset, const Ontology& ontology, const SuggestOptions& options) {
  const SceneBinding binding = SceneBinding::bind(ontology, dataset.classes, dataset.predicates);
  const Reasoner reasoner(ontology, binding, options.semantics);
  std::vector<std::vector<Violation>> found(dataset.images.size());
  parallelFor(dataset.images.size(), options.run, [&](size_t i) { found[i] = reasoner.violations(dataset.images[i]); });
  // Per (kind, property[, characteristic]): the evidence.
  std::map<std::tuple<int, int, int>, Evidence> evidence;
  std::vector<size_t> uses(static_cast<size_t>(ontology.propertyCount()), 0);  // asserted triplets of each property
  for (size_t i = 0; i < dataset.images.size(); ++i) {
    const SceneGraph& g = dataset.images[i];
    for (const Triplet& t : g.triplets)
      if (const int p = binding.ontologyProperty(t.p); p >= 0) ++uses[static_cast<size_t>(p)];
    for (const Violation& v : found[i]) {
      if (v.property < 0) continue;
      int kind = -1, characteristic = 0;
      switch (v.kind) {
        case Violation::Kind::Domain: kind = 0; break;
        case Violation::Kind::Range: kind = 1; break;
        case Violation::Kind::Functional: kind = 2, characteristic = static_cast<int>(Characteristic::Functional); break;
        case Violation::Kind::InverseFunctional: kind = 2, characteristic = static_cast<int>(Characteristic::InverseFunctional); break;
        case Violation::Kind::Asymmetric: kind = 2, characteristic = static_cast<int>(Characteristic::Asymmetric); break;
        case Violation::Kind::Irreflexive: kind = 2, characteristic = static_cast<int>(Characteristic::Irreflexive); break;
        default: break;
      }
      if (kind < 0) continue;
      Evidence& e = evidence[{kind, v.property, characteristic}];
      e.images.insert(i);
      for (const Fact& f : v.facts) {
        if (!f.asserted) continue;
        for (size_t k = 0; k < g.triplets.size(); ++k)
          if (g.triplets[k].s == f.s && g.triplets[k].o == f.o && binding.ontologyProperty(g.triplets[k].p) == f.property) e.triplets.insert({i, static_cast<int>(k)});
        const int end = kind == 1 ? f.o : f.s;
        if (kind < 2 && end >= 0 && static_cast<size_t>(end) < g.objects.size())
          if (const int c = binding.ontologyClass(g.objects[static_cast<size_t>(end)].cls); c >= 0) e.classes.insert(c);
      }
    }
  }
  std::vector<AxiomProposal> out;
  for (const auto& [key, e] : evidence) {
    const auto [kind, property, characteristic] = key;
    AxiomProposal p;
    p.property = property;
    p.support = e.triplets.size();
    for (size_t i : e.images) p.images.push_back(dataset.images[i].id);
    const size_t used = std::max<size_t>(1, uses[static_cast<size_t>(property)]);
    p.confidence = static_cast<double>(p.support) / static_cast<double>(used);
    if (p.support < options.minSupport || p.confidence < options.minConfidence) continue;
    const ObjectProperty& prop = ontology.property(property);
    if (kind < 2) {
      p.kind = kind == 0 ? AxiomProposal::Kind::WidenDomain : AxiomProposal::Kind::WidenRange;
      for (const AxiomSource& src : kind == 0 ? prop.domains : prop.ranges)
        if (src.via.empty())
          for (int c : namedClasses(ontology, src.expr)) p.from.push_back(c);
      std::vector<int> all(e.classes.begin(), e.classes.end());
      all.insert(all.end(), p.from.begin(), p.from.end());
      p.to = lowestCommonAncestor(ontology, all);
      std::string from;
      for (int c : p.from) from += (from.empty() ? "" : " ⊔ ") + ontology.classes()[static_cast<size_t>(c)].label;
      p.summary = std::string("widen the ") + (kind == 0 ? "domain" : "range") + " of " + prop.label + " from " + (from.empty() ? "its expression" : from) +
                  " to " + (p.to >= 0 ? ontology.classes()[static_cast<size_t>(p.to)].label : std::string("owl:Thing")) + ": " +
                  std::to_string(p.support) + " triplets in " + std::to_string(p.images.size()) + " images";
    } else {
      p.kind = AxiomProposal::Kind::DropCharacteristic;
      p.characteristic = static_cast<Characteristic>(characteristic);
      const char* name = characteristic == static_cast<int>(Characteristic::Functional)          ? "functional"
                         : characteristic == static_cast<int>(Characteristic::InverseFunctional) ? "inverse-functional"
                         : characteristic == static_cast<int>(Characteristic::Asymmetric)        ? "asymmetric"
                                                                                                  : "irreflexive";
      p.summary = std::string("drop ") + name + " from " + prop.label + ": " + std::to_string(p.support) + " triplets in " +
                  std::to_string(p.images.size()) + " images break it";
    }
    out.push_back(std::move(p));
  }
  std::stable_sort(out.begin(), out.end(), [](const AxiomProposal& a, const AxiomProposal& b) { return a.support > b.support; });
  return out;
}

namespace {

constexpr const char* kRdfsDomain = "http://www.w3.org/2000/01/rdf-schema#domain";
constexpr const char* kRdfsRange = "http://www.w3.org/2000/01/rdf-schema#range";
constexpr const char* kRdfType = "http://www.w3.org/1999/02/22-rdf-syntax-ns#type";
constexpr const char* kThing = "http://www.w3.org/2002/07/owl#Thing";

std::string iri(const std::string& s) { return "<" + s + ">"; }

const char* characteristicIri(Characteristic c) {
  switch (c) {
    case Characteristic::Functional: return "http://www.w3.org/2002/07/owl#FunctionalProperty";
    case Characteristic::InverseFunctional: return "http://www.w3.org/2002/07/owl#InverseFunctionalProperty";
    case Characteristic::Asymmetric: return "http://www.w3.org/2002/07/owl#AsymmetricProperty";
    case Characteristic::Irreflexive: return "http://www.w3.org/2002/07/owl#IrreflexiveProperty";
    default: return "";
  }
}

struct Change {
  std::vector<std::string> remove, add;  // triples, one line each, without the final " ."
  bool simple = true;
};

Change changeOf(const AxiomProposal& p, const Ontology& o) {
  Change c;
  const ObjectProperty& prop = o.property(p.property);
  const std::string s = iri(prop.iri);
  if (p.kind == AxiomProposal::Kind::DropCharacteristic) {
    c.remove.push_back(s + " " + iri(kRdfType) + " " + iri(characteristicIri(p.characteristic)));
    return c;
  }
  const bool domain = p.kind == AxiomProposal::Kind::WidenDomain;
  const std::vector<ExprId>& declared = domain ? prop.declaredDomains : prop.declaredRanges;
  if (declared.size() != 1 || o.expr(declared[0]).kind != ClassExpression::Kind::Named) {
    c.simple = false;
    return c;
  }
  const std::string predicate = iri(domain ? kRdfsDomain : kRdfsRange);
  c.remove.push_back(s + " " + predicate + " " + iri(o.classes()[static_cast<size_t>(o.expr(declared[0]).cls)].iri));
  c.add.push_back(s + " " + predicate + " " + iri(p.to >= 0 ? o.classes()[static_cast<size_t>(p.to)].iri : std::string(kThing)));
  return c;
}

}  // namespace

std::string turtlePatch(const std::vector<AxiomProposal>& proposals, const Ontology& ontology) {
  std::string out = "# OG-SGG ontology patch: " + std::to_string(proposals.size()) + " proposals from annotation evidence\n";
  for (const AxiomProposal& p : proposals) {
    const Change c = changeOf(p, ontology);
    out += "\n# " + std::string(proposalKindName(p.kind)) + ": " + p.summary + "\n";
    if (!c.simple) {
      out += "# (its " + std::string(p.kind == AxiomProposal::Kind::WidenDomain ? "domain" : "range") +
             " is not one named class on the property: left out, to be changed by hand)\n";
      continue;
    }
    out += "# remove\n";
    for (const std::string& t : c.remove) out += t + " .\n";
    out += "# add\n";
    for (const std::string& t : c.add) out += t + " .\n";
  }
  return out;
}

std::string sparqlUpdate(const std::vector<AxiomProposal>& proposals, const Ontology& ontology) {
  std::vector<std::string> remove, add;
  for (const AxiomProposal& p : proposals) {
    const Change c = changeOf(p, ontology);
    if (!c.simple) continue;
    remove.insert(remove.end(), c.remove.begin(), c.remove.end());
    add.insert(add.end(), c.add.begin(), c.add.end());
  }
  std::string out = "DELETE DATA {\n";
  for (const std::string& t : remove) out += "  " + t + " .\n";
  out += "} ;\nINSERT DATA {\n";
  for (const std::string& t : add) out += "  " + t + " .\n";
  return out + "}\n";
}

Result<RdfGraph> patchedGraph(const RdfGraph& graph, const std::vector<AxiomProposal>& proposals, const Ontology& ontology) {
  RdfGraph g = graph;
  std::vector<std::array<std::string, 3>> remove;
  std::string add;
  auto unwrap = [](const std::string& t) {  // "<s> <p> <o>" -> {s, p, o}
    std::array<std::string, 3> out;
    size_t at = 0;
    for (std::string& part : out) {
      const size_t a = t.find('<', at), b = t.find('>', a);
      part = t.substr(a + 1, b - a - 1);
      at = b + 1;
    }
    return out;
  };
  for (const AxiomProposal& p : proposals) {
    const Change c = changeOf(p, ontology);
    for (const std::string& t : c.remove) remove.push_back(unwrap(t));
    for (const std::string& t : c.add) add += t + " .\n";
  }
  g.removeIriTriples(remove);
  if (!add.empty())
    if (auto s = g.addText(add, "patch", {RdfSyntax::NTriples, ""}); !s) return s.error();
  return g;
}

Status measureEffects(std::vector<AxiomProposal>& proposals, const RdfGraph& graph, const Ontology& ontology, const Dataset& dataset, Semantics semantics) {
  auto cells = [&](const Ontology& o) {
    const SceneBinding b = SceneBinding::bind(o, dataset.classes, dataset.predicates);
    return std::make_pair(b, ConstraintTensor::build(o, b.classes, semantics));
  };
  // Before and after both from the graph (an ontology loaded with its imports would differ from its main file's
  // graph by more than the patch).
  auto original = Ontology::fromGraph(graph);
  if (!original) return original.error();
  const auto [binding, before] = cells(*original);
  for (AxiomProposal& p : proposals) {
    auto patched = patchedGraph(graph, {p}, ontology);
    if (!patched) return patched.error();
    auto changed = Ontology::fromGraph(*patched);
    if (!changed) return changed.error();
    const auto [b2, after] = cells(*changed);
    p.cellsAdded = p.cellsRemoved = 0;
    const int K = dataset.classes.size();
    for (int v = 0; v < dataset.predicates.size(); ++v) {
      const int q1 = binding.ontologyProperty(v), q2 = b2.ontologyProperty(v);
      if (q1 < 0 || q2 < 0) continue;
      for (int s = 0; s < K; ++s)
        for (int o = 0; o < K; ++o) {
          if (binding.ontologyClass(s) < 0 || binding.ontologyClass(o) < 0) continue;
          const bool was = before.allowed(s, o, q1), now = after.allowed(s, o, q2);
          p.cellsAdded += now && !was;
          p.cellsRemoved += was && !now;
        }
    }
  }
  return okStatus();
}

std::string proposalsMarkdown(const std::vector<AxiomProposal>& proposals, const Ontology& ontology) {
  (void)ontology;
  std::string out = "# Suggested ontology changes: " + std::to_string(proposals.size()) + "\n\n";
  if (proposals.empty()) return out + "Nothing the annotation asks for above the thresholds.\n";
  out += "| # | change | support | images | confidence | cells of C added / removed |\n|---:|---|---:|---|---:|---|\n";
  size_t n = 0;
  for (const AxiomProposal& p : proposals) {
    std::string images;
    for (size_t k = 0; k < p.images.size() && k < 5; ++k) images += (k ? ", " : "") + p.images[k];
    if (p.images.size() > 5) images += ", … (" + std::to_string(p.images.size()) + ")";
    char conf[16];
    std::snprintf(conf, sizeof conf, "%.2f", p.confidence);
    out += "| " + std::to_string(++n) + " | " + p.summary + " | " + std::to_string(p.support) + " | " + images + " | " + conf + " | " +
           (p.cellsAdded < 0 ? std::string("—") : "+" + std::to_string(p.cellsAdded) + " / −" + std::to_string(p.cellsRemoved)) + " |\n";
  }
  return out;
}

}  // namespace ogsgg
