#include "core/curate/annotation_noise.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <tuple>
#include <unordered_map>

#include <nlohmann/json.hpp>

#include "core/curate/vocabulary_axioms.h"
#include "core/ontology/reasoner.h"
#include "core/scene/formats/json_support.h"
#include "core/util/splitmix.h"
#include "core/util/text.h"

namespace ogsgg {

namespace {

// The draws of one image, the same on every machine.
struct Draw {
  uint64_t state;
  double unit() { return splitmixUnit(state); }
  size_t below(size_t n) { return static_cast<size_t>(splitmix64(state) % n); }
};

using Key = std::tuple<int, int, int>;  // (s, p, o)

}  // namespace

const char* injectedKindName(InjectedError::Kind kind) {
  switch (kind) {
    case InjectedError::Kind::WrongPredicate: return "wrong-predicate";
    case InjectedError::Kind::Reversed: return "reversed";
    case InjectedError::Kind::Missing: return "missing";
    case InjectedError::Kind::DuplicateBox: return "duplicate-box";
  }
  return "?";
}

size_t NoiseManifest::count(InjectedError::Kind kind) const {
  return static_cast<size_t>(std::count_if(errors.begin(), errors.end(), [kind](const InjectedError& e) { return e.kind == kind; }));
}

Result<NoiseRates> parseNoiseRates(const std::string& spec) {
  NoiseRates r;
  for (const std::string& part : [&] {
         std::vector<std::string> parts;
         size_t start = 0;
         while (start <= spec.size()) {
           const size_t comma = spec.find(',', start);
           parts.push_back(trim(spec.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
           if (comma == std::string::npos) break;
           start = comma + 1;
         }
         return parts;
       }()) {
    if (part.empty()) continue;
    const size_t eq = part.find('=');
    const std::string name = trim(part.substr(0, eq));
    double* slot = name == "wrong" ? &r.wrong : name == "reversed" ? &r.reversed : name == "missing" ? &r.missing : name == "duplicate" ? &r.duplicate : nullptr;
    if (!slot) return makeError("--noise: unknown kind \"" + printable(name, 40) + "\" (wrong, reversed, missing, duplicate)");
    if (eq == std::string::npos) return makeError("--noise: " + name + " needs a rate, e.g. " + name + "=0.05");
    const std::string value = trim(part.substr(eq + 1));
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end) return makeError("--noise: " + name + "=" + printable(value, 40) + " is not a rate from 0 to 1");
    *slot = v;
  }
  if (auto s = checkNoiseRates(r); !s) return s.error();
  return r;
}

Status checkNoiseRates(const NoiseRates& r) {
  for (auto [name, v] : {std::pair{"wrong", r.wrong}, {"reversed", r.reversed}, {"missing", r.missing}, {"duplicate", r.duplicate}})
    if (!(v >= 0 && v <= 1)) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%s=%g", name, v);
      return makeError(std::string("--noise: ") + buf + " is not a rate from 0 to 1");
    }
  if (r.wrong + r.reversed + r.missing > 1 + 1e-12)
    return makeError("--noise: wrong + reversed + missing is more than 1 (each triplet takes at most one error)");
  return okStatus();
}

NoiseManifest injectNoise(Dataset& dataset, const Ontology& ontology, const NoiseRates& rates, unsigned seed, Semantics semantics) {
  NoiseManifest manifest;
  manifest.seed = seed;
  manifest.rates = rates;
  // C over the dataset's ids; a class or predicate the ontology lacks allows nothing here (no error is made of it).
  const VocabularyAxioms axioms(ontology, dataset.classes, dataset.predicates, semantics);
  const Reasoner reasoner(ontology, axioms.binding, semantics);
  const int P = dataset.predicates.size();
  auto allowed = [&](int cs, int co, int p) { return axioms.allowed(cs, co, p); };
  for (size_t i = 0; i < dataset.images.size(); ++i) {
    SceneGraph& g = dataset.images[i];
    Draw draw{(static_cast<uint64_t>(seed) << 32) ^ (0xA0761D6478BD642Full * (i + 1))};
    std::set<Key> clean;
    for (const Triplet& t : reasoner.closure(g).triplets) clean.insert({t.s, t.p, t.o});
    std::set<Key> noisy;
    for (const Triplet& t : g.triplets) noisy.insert({t.s, t.p, t.o});
    std::vector<Triplet> kept;
    for (const Triplet& t : g.triplets) {
      const double u = draw.unit();
      const int cs = g.objects[static_cast<size_t>(t.s)].cls, co = g.objects[static_cast<size_t>(t.o)].cls;
      if (u < rates.wrong) {
        std::vector<int> options;
        for (int q = 0; q < P; ++q)
          if (q != t.p && q != axioms.inverse[static_cast<size_t>(t.p)] && allowed(cs, co, q) && !clean.count({t.s, q, t.o}) && !noisy.count({t.s, q, t.o}))
            options.push_back(q);
        if (!options.empty()) {
          const Triplet wrong{t.s, options[draw.below(options.size())], t.o};
          noisy.erase({t.s, t.p, t.o});
          noisy.insert({wrong.s, wrong.p, wrong.o});
          manifest.errors.push_back({InjectedError::Kind::WrongPredicate, g.id, wrong, t, -1, -1});
          kept.push_back(wrong);
          continue;
        }
      } else if (u < rates.wrong + rates.reversed) {
        if (!axioms.symmetric[static_cast<size_t>(t.p)] && allowed(co, cs, t.p) && !clean.count({t.o, t.p, t.s}) && !noisy.count({t.o, t.p, t.s})) {
          const Triplet reversed{t.o, t.p, t.s};
          noisy.erase({t.s, t.p, t.o});
          noisy.insert({reversed.s, reversed.p, reversed.o});
          manifest.errors.push_back({InjectedError::Kind::Reversed, g.id, reversed, t, -1, -1});
          kept.push_back(reversed);
          continue;
        }
      } else if (u < rates.wrong + rates.reversed + rates.missing) {
        noisy.erase({t.s, t.p, t.o});
        manifest.errors.push_back({InjectedError::Kind::Missing, g.id, {-1, -1, -1}, t, -1, -1});
        continue;
      }
      kept.push_back(t);
    }
    g.triplets = std::move(kept);
    const size_t n = g.objects.size();
    for (size_t k = 0; k < n; ++k) {
      if (!(draw.unit() < rates.duplicate)) continue;
      SceneObject copy = g.objects[k];
      copy.box.x += std::floor(copy.box.w / 50);  // IoU about 0.92 with the original
      copy.box.y += std::floor(copy.box.h / 50);
      g.objects.push_back(copy);
      manifest.errors.push_back({InjectedError::Kind::DuplicateBox, g.id, {-1, -1, -1}, {-1, -1, -1}, static_cast<int>(g.objects.size()) - 1,
                                 static_cast<int>(k)});
    }
  }
  return manifest;
}

size_t restateTriplets(Dataset& dataset, const Ontology& ontology, double rate, unsigned seed, Semantics semantics) {
  const VocabularyAxioms axioms(ontology, dataset.classes, dataset.predicates, semantics);
  size_t restated = 0;
  for (size_t i = 0; i < dataset.images.size(); ++i) {
    SceneGraph& g = dataset.images[i];
    Draw draw{(static_cast<uint64_t>(seed) << 32) ^ (0x9E3779B97F4A7C15ull * (i + 1))};
    std::vector<Triplet> out;
    for (const Triplet& t : g.triplets) {
      const int r = axioms.restated(t.p);
      if (draw.unit() < rate && r >= 0) {
        const Triplet other{t.o, r, t.s};
        if (std::find(g.triplets.begin(), g.triplets.end(), other) == g.triplets.end() && std::find(out.begin(), out.end(), other) == out.end()) {
          out.push_back(other);
          ++restated;
          continue;
        }
      }
      if (std::find(out.begin(), out.end(), t) == out.end()) out.push_back(t);
    }
    g.triplets = std::move(out);
  }
  return restated;
}

std::string manifestJson(const NoiseManifest& m, const Dataset& ds) {
  nlohmann::json errors = nlohmann::json::array();
  for (const InjectedError& e : m.errors) {
    nlohmann::json j{{"image", e.image}, {"kind", injectedKindName(e.kind)}};
    if (e.kind == InjectedError::Kind::DuplicateBox) {
      j["object"] = e.object;
      j["of"] = e.of;
    } else {
      if (e.kind != InjectedError::Kind::Missing) {
        j["s"] = e.annotated.s;
        j["p"] = ds.predicates.name(e.annotated.p);
        j["o"] = e.annotated.o;
      }
      j["truth"] = {e.truth.s, ds.predicates.name(e.truth.p), e.truth.o};
    }
    errors.push_back(std::move(j));
  }
  nlohmann::json out{{"seed", m.seed},
                     {"rates", {{"wrong", m.rates.wrong}, {"reversed", m.rates.reversed}, {"missing", m.rates.missing}, {"duplicate", m.rates.duplicate}}},
                     {"counts", nlohmann::json::object()},
                     {"errors", std::move(errors)}};
  for (auto kind : {InjectedError::Kind::WrongPredicate, InjectedError::Kind::Reversed, InjectedError::Kind::Missing, InjectedError::Kind::DuplicateBox})
    out["counts"][injectedKindName(kind)] = m.count(kind);
  return out.dump(1) + "\n";
}

Result<NoiseManifest> readManifest(const std::string& path, const Dataset& ds) {
  std::string text;
  if (!readFile(path, text)) return makeFileError(path, fileProblem(path));
  return parseManifest(text, path, ds);
}

Result<NoiseManifest> parseManifest(const std::string& text, const std::string& path, const Dataset& ds) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) return jsonSyntaxError(text, path);
  if (!j.is_object() || !j.contains("errors") || !j["errors"].is_array()) return fieldError(path, "errors", "missing or not a list");
  std::unordered_map<std::string, const SceneGraph*> images;
  for (const SceneGraph& g : ds.images) images.emplace(g.id, &g);
  NoiseManifest m;
  if (j.contains("seed") && j["seed"].is_number_unsigned()) m.seed = j["seed"].get<unsigned>();
  if (j.contains("rates") && j["rates"].is_object())
    for (auto [name, slot] : {std::pair{"wrong", &m.rates.wrong}, {"reversed", &m.rates.reversed}, {"missing", &m.rates.missing}, {"duplicate", &m.rates.duplicate}})
      if (j["rates"].contains(name) && j["rates"][name].is_number()) {
        const double v = j["rates"][name].get<double>();
        if (!(v >= 0 && v <= 1)) return fieldError(path, std::string("rates.") + name, "is not a rate from 0 to 1");
        *slot = v;
      }
  for (size_t i = 0; i < j["errors"].size(); ++i) {
    const nlohmann::json& e = j["errors"][i];
    const std::string at = "errors[" + std::to_string(i) + "]";
    if (!e.is_object() || !e.contains("image") || !e["image"].is_string() || !e.contains("kind") || !e["kind"].is_string())
      return fieldError(path, at, "needs \"image\" and \"kind\"");
    auto img = images.find(e["image"].get<std::string>());
    if (img == images.end()) return fieldError(path, at + ".image", "\"" + printable(e["image"].get<std::string>(), 60) + "\" is not an image of the dataset");
    const int n = static_cast<int>(img->second->objects.size());
    InjectedError out;
    out.image = img->first;
    const std::string kind = e["kind"].get<std::string>();
    auto index = [&](const nlohmann::json& v, const std::string& field, int& slot) -> Status {
      if (!v.is_number_integer() || v.get<int64_t>() < 0 || v.get<int64_t>() >= n) return fieldError(path, field, "is not an object index of the image");
      slot = v.get<int>();
      return okStatus();
    };
    auto predicate = [&](const nlohmann::json& v, const std::string& field, int& slot) -> Status {
      const auto p = v.is_string() ? ds.predicates.find(v.get<std::string>()) : std::nullopt;
      if (!p) return fieldError(path, field, "is not a predicate of the dataset");
      slot = *p;
      return okStatus();
    };
    if (kind == "duplicate-box") {
      out.kind = InjectedError::Kind::DuplicateBox;
      if (auto s = index(e.value("object", nlohmann::json()), at + ".object", out.object); !s) return s.error();
      if (auto s = index(e.value("of", nlohmann::json()), at + ".of", out.of); !s) return s.error();
    } else {
      if (kind == "wrong-predicate") out.kind = InjectedError::Kind::WrongPredicate;
      else if (kind == "reversed") out.kind = InjectedError::Kind::Reversed;
      else if (kind == "missing") out.kind = InjectedError::Kind::Missing;
      else return fieldError(path, at + ".kind", "\"" + printable(kind, 40) + "\" is not wrong-predicate, reversed, missing or duplicate-box");
      const nlohmann::json truth = e.value("truth", nlohmann::json());
      if (!truth.is_array() || truth.size() != 3) return fieldError(path, at + ".truth", "is not [subject, predicate, object]");
      if (auto s = index(truth[0], at + ".truth[0]", out.truth.s); !s) return s.error();
      if (auto s = predicate(truth[1], at + ".truth[1]", out.truth.p); !s) return s.error();
      if (auto s = index(truth[2], at + ".truth[2]", out.truth.o); !s) return s.error();
      if (out.kind != InjectedError::Kind::Missing) {
        if (auto s = index(e.value("s", nlohmann::json()), at + ".s", out.annotated.s); !s) return s.error();
        if (auto s = predicate(e.value("p", nlohmann::json()), at + ".p", out.annotated.p); !s) return s.error();
        if (auto s = index(e.value("o", nlohmann::json()), at + ".o", out.annotated.o); !s) return s.error();
      }
    }
    m.errors.push_back(out);
  }
  return m;
}

}  // namespace ogsgg
