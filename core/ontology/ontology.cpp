#include "core/ontology/ontology.h"

#include <algorithm>
#include <set>
#include <unordered_map>

#include "core/ontology/ontology_builder.h"
#include "core/util/text.h"

namespace ogsgg {
namespace {

bool testBit(const std::vector<uint64_t>& bits, int i) { return (bits[static_cast<size_t>(i) >> 6] >> (i & 63)) & 1u; }
void setBit(std::vector<uint64_t>& bits, int i) { bits[static_cast<size_t>(i) >> 6] |= uint64_t{1} << (i & 63); }

template <typename Entity>
NameMatch matchByLabel(const std::vector<Entity>& entities, const std::string& name, bool (*usable)(const Entity&)) {
  NameMatch m;
  const std::string key = matchKey(name);
  if (key.empty()) return m;
  for (size_t i = 0; i < entities.size(); ++i) {
    if (!usable(entities[i])) continue;
    bool hit = false;
    for (const std::string& l : entities[i].labels) hit = hit || matchKey(l) == key;
    if (entities[i].labels.empty()) hit = matchKey(entities[i].label) == key;
    if (hit) m.candidates.push_back(static_cast<int>(i));
  }
  if (m.candidates.empty()) {
    // No label matches: fall back to IRI fragments (ontologies labelled in another language).
    for (size_t i = 0; i < entities.size(); ++i)
      if (usable(entities[i]) && matchKey(iriFragment(entities[i].iri)) == key) m.candidates.push_back(static_cast<int>(i));
  }
  if (m.candidates.size() == 1) m.index = m.candidates.front();
  return m;
}

// matchByLabel for many names at once: every entity's keys computed once (a 2,000-class selection by
// name would otherwise compute 4 M keys). Same rule, same candidate order.
template <typename Entity>
std::vector<NameMatch> matchAllByLabel(const std::vector<Entity>& entities, const std::vector<std::string>& names,
                                       bool (*usable)(const Entity&)) {
  std::unordered_map<std::string, std::vector<int>> byLabel, byFragment;
  auto add = [](std::vector<int>& v, int i) {
    if (v.empty() || v.back() != i) v.push_back(i);
  };
  for (size_t i = 0; i < entities.size(); ++i) {
    if (!usable(entities[i])) continue;
    const int id = static_cast<int>(i);
    if (entities[i].labels.empty()) add(byLabel[matchKey(entities[i].label)], id);
    for (const std::string& l : entities[i].labels) add(byLabel[matchKey(l)], id);
    add(byFragment[matchKey(iriFragment(entities[i].iri))], id);
  }
  std::vector<NameMatch> out;
  out.reserve(names.size());
  for (const std::string& name : names) {
    NameMatch m;
    const std::string key = matchKey(name);
    if (!key.empty()) {
      if (auto it = byLabel.find(key); it != byLabel.end()) m.candidates = it->second;
      else if (auto f = byFragment.find(key); f != byFragment.end()) m.candidates = f->second;
    }
    if (m.candidates.size() == 1) m.index = m.candidates.front();
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace

const char* characteristicName(Characteristic c) {
  switch (c) {
    case Characteristic::Functional: return "functional";
    case Characteristic::InverseFunctional: return "inverse functional";
    case Characteristic::Transitive: return "transitive";
    case Characteristic::Symmetric: return "symmetric";
    case Characteristic::Asymmetric: return "asymmetric";
    case Characteristic::Reflexive: return "reflexive";
    case Characteristic::Irreflexive: return "irreflexive";
  }
  return "?";
}

std::string OntologyNote::text() const {
  std::string where = file;
  if (!where.empty() && line > 0) where += ":" + std::to_string(line);
  std::string out = where.empty() ? "" : where + ": ";
  out += kind == Kind::Unsupported ? "unsupported: " : "warning: ";
  if (!entity.empty()) out += entity + ": ";
  return out + message;
}

Result<Ontology> Ontology::fromGraph(const RdfGraph& graph) {
  OntologyBuilder builder(graph);
  return builder.build();
}

// Everything derived from the asserted axioms: ancestor sets and effective domains/ranges.
void Ontology::finish() {
  const int n = classCount();
  const size_t words = (static_cast<size_t>(n) + 63) / 64;
  m_ancestorList.assign(static_cast<size_t>(n), {});
  m_ancestorBits.assign(static_cast<size_t>(n), {});
  std::vector<int> seen(static_cast<size_t>(n), -1);  // the class whose search last reached it
  for (int c = 0; c < n; ++c) {
    std::vector<int> found{c};
    seen[static_cast<size_t>(c)] = c;
    for (size_t next = 0; next < found.size(); ++next) {  // cycles are harmless: a reached class is never queued again
      const OntologyClass& x = m_classes[static_cast<size_t>(found[next])];
      for (const std::vector<int>* edges : {&x.parents, &x.equivalents})
        for (int y : *edges)
          if (seen[static_cast<size_t>(y)] != c) {
            seen[static_cast<size_t>(y)] = c;
            found.push_back(y);
          }
    }
    if (found.size() * sizeof(int) > words * sizeof(uint64_t)) {
      std::vector<uint64_t>& bits = m_ancestorBits[static_cast<size_t>(c)];
      bits.assign(words, 0);
      for (int y : found) setBit(bits, y);
    } else {
      std::sort(found.begin(), found.end());
      m_ancestorList[static_cast<size_t>(c)] = std::move(found);
    }
  }

  // OG-SGG §3.3 / DESIGN.md: several domain axioms intersect; p inverseOf q passes q's range to p's
  // domain and q's domain to p's range; a subproperty inherits its superproperties' axioms. A symmetric
  // property is its own inverse, so its domain and range constrain each other the same way.
  for (ObjectProperty& p : m_properties) {
    p.domains.clear();
    p.ranges.clear();
  }
  for (int i = 0; i < propertyCount(); ++i) {
    ObjectProperty& p = m_properties[static_cast<size_t>(i)];
    for (ExprId e : p.declaredDomains) p.domains.push_back({e, i, false, ""});
    for (ExprId e : p.declaredRanges) p.ranges.push_back({e, i, true, ""});
  }
  auto add = [](std::vector<AxiomSource>& into, const AxiomSource& src, const std::string& step) {
    for (const AxiomSource& have : into)
      if (have.expr == src.expr && have.fromProperty == src.fromProperty && have.fromRange == src.fromRange) return false;
    AxiomSource copy = src;
    copy.via = src.via.empty() ? step : src.via + ", " + step;
    into.push_back(std::move(copy));
    return true;
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (int i = 0; i < propertyCount(); ++i) {
      std::vector<int> inverses = m_properties[static_cast<size_t>(i)].inverses;
      if (m_properties[static_cast<size_t>(i)].has(Characteristic::Symmetric)) inverses.push_back(i);
      for (int q : inverses) {
        const std::string step = q == i ? "symmetric" : "inverse of " + m_properties[static_cast<size_t>(q)].label;
        const std::vector<AxiomSource> qd = m_properties[static_cast<size_t>(q)].domains;
        const std::vector<AxiomSource> qr = m_properties[static_cast<size_t>(q)].ranges;
        for (const AxiomSource& s : qr) changed |= add(m_properties[static_cast<size_t>(i)].domains, s, step);
        for (const AxiomSource& s : qd) changed |= add(m_properties[static_cast<size_t>(i)].ranges, s, step);
      }
      for (int q : m_properties[static_cast<size_t>(i)].superProperties) {
        const std::string step = "subproperty of " + m_properties[static_cast<size_t>(q)].label;
        const std::vector<AxiomSource> qd = m_properties[static_cast<size_t>(q)].domains;
        const std::vector<AxiomSource> qr = m_properties[static_cast<size_t>(q)].ranges;
        for (const AxiomSource& s : qd) changed |= add(m_properties[static_cast<size_t>(i)].domains, s, step);
        for (const AxiomSource& s : qr) changed |= add(m_properties[static_cast<size_t>(i)].ranges, s, step);
      }
    }
  }
  buildRestrictionRules();
}

std::optional<int> Ontology::classByIri(const std::string& iri) const {
  for (size_t i = 0; i < m_classes.size(); ++i)
    if (m_classes[i].iri == iri) return static_cast<int>(i);
  return std::nullopt;
}

std::optional<int> Ontology::propertyByIri(const std::string& iri) const {
  for (size_t i = 0; i < m_properties.size(); ++i)
    if (m_properties[i].iri == iri) return static_cast<int>(i);
  return std::nullopt;
}

NameMatch Ontology::matchClass(const std::string& name) const {
  return matchByLabel<OntologyClass>(m_classes, name, [](const OntologyClass& c) { return c.declared; });
}

std::vector<NameMatch> Ontology::matchClasses(const std::vector<std::string>& names) const {
  return matchAllByLabel<OntologyClass>(m_classes, names, [](const OntologyClass& c) { return c.declared; });
}

std::vector<NameMatch> Ontology::matchProperties(const std::vector<std::string>& names) const {
  return matchAllByLabel<ObjectProperty>(m_properties, names, [](const ObjectProperty&) { return true; });
}

const char* restrictionKindName(ClassRestriction::Kind kind) {
  switch (kind) {
    case ClassRestriction::Kind::All: return "all values from";
    case ClassRestriction::Kind::Some: return "some values from";
    case ClassRestriction::Kind::HasValue: return "has value";
    case ClassRestriction::Kind::Max: return "at most";
    case ClassRestriction::Kind::Min: return "at least";
    case ClassRestriction::Kind::Exactly: return "exactly";
  }
  return "?";
}

std::vector<std::pair<int, const ClassRestriction*>> Ontology::restrictionsOf(int c) const {
  std::vector<std::pair<int, const ClassRestriction*>> out;
  for (const ClassRestriction& r : cls(c).restrictions) out.push_back({c, &r});
  auto add = [&](int a) {
    if (a != c)
      for (const ClassRestriction& r : cls(a).restrictions) out.push_back({a, &r});
  };
  // The ancestors as stored (a sorted list, or a bitset where that is smaller): never a pass over every class.
  const std::vector<uint64_t>& bits = m_ancestorBits.at(static_cast<size_t>(c));
  if (bits.empty()) {
    for (int a : m_ancestorList[static_cast<size_t>(c)]) add(a);
  } else {
    for (size_t w = 0; w < bits.size(); ++w)
      for (uint64_t b = bits[w]; b; b &= b - 1) add(static_cast<int>(w * 64) + __builtin_ctzll(b));
  }
  return out;
}

std::string Ontology::describe(const ClassRestriction& r) const {
  const std::string p = r.property >= 0 ? property(r.property).label : "?";
  const std::string on = r.inverse ? "inverse(" + p + ")" : p;
  const std::string filler = r.filler >= 0 ? "." + describe(r.filler) : "";
  switch (r.kind) {
    case ClassRestriction::Kind::All: return "\u2200 " + on + filler;
    case ClassRestriction::Kind::Some: return "\u2203 " + on + filler;
    case ClassRestriction::Kind::HasValue: return on + " \u220b " + iriFragment(r.value);
    case ClassRestriction::Kind::Max: return "\u2264 " + std::to_string(r.cardinality) + " " + on + filler;
    case ClassRestriction::Kind::Min: return "\u2265 " + std::to_string(r.cardinality) + " " + on + filler;
    case ClassRestriction::Kind::Exactly: return "= " + std::to_string(r.cardinality) + " " + on + filler;
  }
  return "?";
}

NameMatch Ontology::matchProperty(const std::string& name) const {
  return matchByLabel<ObjectProperty>(m_properties, name, [](const ObjectProperty&) { return true; });
}

bool Ontology::isSubClassOf(int sub, int super) const {
  const std::vector<uint64_t>& bits = m_ancestorBits.at(static_cast<size_t>(sub));
  if (!bits.empty()) return testBit(bits, super);
  const std::vector<int>& list = m_ancestorList[static_cast<size_t>(sub)];
  return std::binary_search(list.begin(), list.end(), super);
}

std::vector<int> Ontology::declaredClasses() const {
  std::vector<int> out;
  for (int i = 0; i < classCount(); ++i)
    if (m_classes[static_cast<size_t>(i)].declared) out.push_back(i);
  return out;
}

std::vector<int> Ontology::ownClasses() const {
  std::vector<int> out;
  for (int i = 0; i < classCount(); ++i)
    if (m_classes[static_cast<size_t>(i)].declared && m_classes[static_cast<size_t>(i)].file == 0) out.push_back(i);
  return out;
}

std::vector<int> Ontology::leafClasses() const {
  std::vector<int> out;
  for (int c : declaredClasses()) {
    bool hasStrictSub = false;
    for (int d : declaredClasses())
      if (d != c && isSubClassOf(d, c) && !isSubClassOf(c, d)) {
        hasStrictSub = true;
        break;
      }
    if (!hasStrictSub) out.push_back(c);
  }
  return out;
}

bool Ontology::areDisjoint(int a, int b) const {
  for (int x = 0; x < classCount(); ++x) {
    if (!isSubClassOf(a, x)) continue;
    for (int y : m_classes[static_cast<size_t>(x)].disjoints)
      if (isSubClassOf(b, y)) return true;
  }
  return false;
}

std::optional<std::pair<int, int>> Ontology::incoherence(int c) const {
  for (int x = 0; x < classCount(); ++x) {
    if (!isSubClassOf(c, x)) continue;
    for (int y : m_classes[static_cast<size_t>(x)].disjoints)
      if (isSubClassOf(c, y)) return std::make_pair(std::min(x, y), std::max(x, y));
  }
  return std::nullopt;
}

bool Ontology::satisfies(int c, ExprId e) const {
  const ClassExpression& x = expr(e);
  switch (x.kind) {
    case ClassExpression::Kind::Thing: return true;
    case ClassExpression::Kind::Nothing: return false;
    case ClassExpression::Kind::Named: return isSubClassOf(c, x.cls);
    case ClassExpression::Kind::Union:
      return std::any_of(x.operands.begin(), x.operands.end(), [&](ExprId o) { return satisfies(c, o); });
    case ClassExpression::Kind::Intersection:
      return std::all_of(x.operands.begin(), x.operands.end(), [&](ExprId o) { return satisfies(c, o); });
    case ClassExpression::Kind::Complement: return !satisfies(c, x.operands.at(0));
  }
  return false;
}

bool Ontology::satisfiesAll(int c, const std::vector<AxiomSource>& axioms) const {
  return std::all_of(axioms.begin(), axioms.end(), [&](const AxiomSource& a) { return satisfies(c, a.expr); });
}

std::string Ontology::describe(ExprId e) const {
  const ClassExpression& x = expr(e);
  auto operand = [&](ExprId o) {
    const ClassExpression& y = expr(o);
    const bool compound = (y.kind == ClassExpression::Kind::Union || y.kind == ClassExpression::Kind::Intersection) &&
                          y.operands.size() > 1;
    return compound ? "(" + describe(o) + ")" : describe(o);
  };
  auto joined = [&](const char* op) {
    std::vector<std::string> parts;
    for (ExprId o : x.operands) parts.push_back(operand(o));
    return join(parts, op);
  };
  switch (x.kind) {
    case ClassExpression::Kind::Thing: return "anything";
    case ClassExpression::Kind::Nothing: return "nothing";
    case ClassExpression::Kind::Named: return cls(x.cls).label;
    case ClassExpression::Kind::Union: return x.operands.empty() ? "nothing (an empty union)" : joined(" or ");
    case ClassExpression::Kind::Intersection: return x.operands.empty() ? "anything" : joined(" and ");
    case ClassExpression::Kind::Complement: return "not " + operand(x.operands.at(0));
  }
  return "?";
}

std::string Ontology::describe(const std::vector<AxiomSource>& axioms) const {
  std::vector<std::string> parts;
  for (const AxiomSource& a : axioms) {
    std::string d = describe(a.expr);
    if (std::find(parts.begin(), parts.end(), d) == parts.end()) parts.push_back(std::move(d));
  }
  if (parts.empty()) return "anything";
  if (parts.size() > 1)
    for (std::string& d : parts)
      if (d.find(" or ") != std::string::npos || d.find(" and ") != std::string::npos) d = "(" + d + ")";
  return join(parts, " and ");
}

std::string Ontology::hierarchyPath(int c) const {
  std::vector<std::string> path{cls(c).label};
  std::set<int> seen{c};
  for (int x = c; !cls(x).parents.empty();) {
    x = cls(x).parents.front();
    if (!seen.insert(x).second) break;
    path.push_back(cls(x).label);
  }
  std::reverse(path.begin(), path.end());
  return join(path, " > ");
}

}  // namespace ogsgg
