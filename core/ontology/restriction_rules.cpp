// The class restrictions that prune, as rules on triplets (DESIGN.md "Class-local restrictions and property
// chains"), and the text that names them. "q ⊑ p" is read on the property graph the domain/range derivation
// uses: q is p, a sub-property of p (transitively), or reaches p through named inverses and symmetric properties.

#include <string>
#include <vector>

#include "core/ontology/ontology.h"
#include "core/util/text.h"

namespace ogsgg {

const char* semanticsName(Semantics s) { return s == Semantics::Paper ? "paper" : "restrictions"; }

Result<Semantics> parseSemantics(const std::string& name) {
  if (name == "paper") return Semantics::Paper;
  if (name == "restrictions") return Semantics::Restrictions;
  return makeError("unknown semantics \"" + printable(name, 40) + "\" (paper: domain and range only, as the paper; "
                   "restrictions: also class restrictions and property chains)");
}

bool isExpectedRelation(const ClassRestriction& r) {
  switch (r.kind) {
    case ClassRestriction::Kind::Some:
    case ClassRestriction::Kind::HasValue: return true;
    case ClassRestriction::Kind::Min:
    case ClassRestriction::Kind::Exactly: return r.cardinality >= 1;
    case ClassRestriction::Kind::All:
    case ClassRestriction::Kind::Max: return false;
  }
  return false;
}

const char* restrictionUseName(const ClassRestriction& r) {
  const bool bound = r.kind == ClassRestriction::Kind::Max || r.kind == ClassRestriction::Kind::Exactly;
  if (r.kind == ClassRestriction::Kind::All || (bound && r.cardinality == 0)) return "prunes";
  if (bound && r.cardinality == 1) return r.kind == ClassRestriction::Kind::Exactly ? "at most one, expected" : "at most one";
  if (isExpectedRelation(r)) return "expected";
  return "listed";
}

void Ontology::buildRestrictionRules() {
  m_rules.clear();
  const int n = propertyCount();
  const size_t words = (static_cast<size_t>(n) + 63) / 64;
  // reach[q][d]: the properties p with q(s, o) ⇒ p(s, o) (d = 0) or p(o, s) (d = 1), found on the 2n nodes
  // (property, direction): a super-property keeps the direction, an inverse (or symmetry) flips it.
  std::vector<std::vector<uint64_t>> reachFwd, reachBwd;
  bool any = false;
  for (const OntologyClass& c : m_classes) any = any || !c.restrictions.empty();
  if (!any) return;
  reachFwd.assign(static_cast<size_t>(n), std::vector<uint64_t>(words, 0));
  reachBwd = reachFwd;
  for (int q = 0; q < n; ++q) {
    std::vector<uint8_t> seen(static_cast<size_t>(n) * 2, 0);
    std::vector<std::pair<int, int>> todo{{q, 0}};
    seen[static_cast<size_t>(q) * 2] = 1;
    while (!todo.empty()) {
      const auto [p, d] = todo.back();
      todo.pop_back();
      (d == 0 ? reachFwd : reachBwd)[static_cast<size_t>(q)][static_cast<size_t>(p) >> 6] |= uint64_t{1} << (p & 63);
      const ObjectProperty& prop = property(p);
      auto visit = [&](int r, int dir) {
        uint8_t& s = seen[static_cast<size_t>(r) * 2 + static_cast<size_t>(dir)];
        if (!s) {
          s = 1;
          todo.push_back({r, dir});
        }
      };
      for (int r : prop.superProperties) visit(r, d);
      for (int r : prop.inverses) visit(r, 1 - d);
      if (prop.has(Characteristic::Symmetric)) visit(p, 1 - d);
    }
  }
  for (int c = 0; c < classCount(); ++c) {
    const std::vector<ClassRestriction>& own = m_classes[static_cast<size_t>(c)].restrictions;
    for (size_t k = 0; k < own.size(); ++k) {
      const ClassRestriction& r = own[k];
      RestrictionRule rule;
      rule.cls = c;
      rule.restriction = static_cast<int>(k);
      const bool zero = (r.kind == ClassRestriction::Kind::Max || r.kind == ClassRestriction::Kind::Exactly) && r.cardinality == 0;
      const bool one = (r.kind == ClassRestriction::Kind::Max || r.kind == ClassRestriction::Kind::Exactly) && r.cardinality == 1;
      if (r.kind == ClassRestriction::Kind::All) {
        rule.kind = RestrictionRule::Kind::Values;
        rule.filler = r.filler;
      } else if (zero) {  // ≤ 0 p.D = ∀p.¬D; ≤ 0 p = ∀p.Nothing
        rule.kind = RestrictionRule::Kind::Values;
        rule.filler = r.filler;
        rule.negated = r.filler >= 0;
      } else if (one) {
        rule.kind = RestrictionRule::Kind::AtMostOne;
        rule.filler = r.filler;
      } else {
        continue;
      }
      std::vector<uint64_t> f(words, 0), b(words, 0);
      for (int q = 0; q < n; ++q) {
        const uint64_t bit = uint64_t{1} << (q & 63);
        if (RestrictionRule::has(reachFwd[static_cast<size_t>(q)], r.property)) f[static_cast<size_t>(q) >> 6] |= bit;
        if (RestrictionRule::has(reachBwd[static_cast<size_t>(q)], r.property)) b[static_cast<size_t>(q) >> 6] |= bit;
      }
      // [owl:inverseOf p]: the restriction reads p backwards, so the two sets trade places.
      rule.forward = r.inverse ? b : f;
      rule.backward = r.inverse ? f : b;
      m_rules.push_back(std::move(rule));
    }
  }
}

bool Ontology::ruleAdmits(const RestrictionRule& rule, int c) const {
  if (rule.filler < 0) return rule.kind == RestrictionRule::Kind::AtMostOne;  // ≤ 0 p: nothing; ≤ 1 p: every end counts
  if (c < 0) return true;  // an unknown class is never pruned
  return satisfies(c, rule.filler) != rule.negated;
}

std::string Ontology::describe(const RestrictionRule& rule) const {
  const ClassRestriction& r = restrictionOf(rule);
  std::string where = r.file.empty() ? "" : " (" + r.file + (r.line > 0 ? ":" + std::to_string(r.line) : "") + ")";
  return describe(r) + " on " + cls(rule.cls).label + where;
}

std::string Ontology::describeChain(int p, size_t k) const {
  std::vector<std::string> steps;
  for (int q : property(p).chains.at(k)) steps.push_back(property(q).label);
  return join(steps, " \u2218 ") + " \u2291 " + property(p).label;
}

}  // namespace ogsgg
