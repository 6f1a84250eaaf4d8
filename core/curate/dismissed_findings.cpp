#include "core/curate/dismissed_findings.h"

#include <nlohmann/json.hpp>

#include "core/scene/formats/json_support.h"
#include "core/util/atomic_file.h"
#include "core/util/text.h"

namespace ogsgg {

namespace {

constexpr const char* kFormat = "ogsgg-dismissed-findings";
constexpr int kVersion = 1;

/** [image, kind, objects, triplet or null, axiom or null]: the key's JSON form. */
nlohmann::json keyArray(const std::string& image, const std::string& kind, const nlohmann::json& objects, const nlohmann::json& triplet,
                        const nlohmann::json& axiom) {
  return nlohmann::json::array({image, kind, objects, triplet, axiom});
}

}  // namespace

std::string DismissedFindings::key(const Finding& f, const Dataset& reviewed) { return keyOf(f, reviewed, true); }

std::string DismissedFindings::keyOf(const Finding& f, const Dataset& reviewed, bool withAxiom) {
  nlohmann::json triplet = nullptr, axiom = nullptr;
  if (f.triplet) triplet = {f.triplet->s, reviewed.predicates.name(f.triplet->p), f.triplet->o};
  // A violation's evidence is "AXIOM: explanation"; the axiom tells two violations of one triplet apart.
  if (withAxiom && f.kind == FindingKind::Violation) axiom = f.evidence.substr(0, f.evidence.find(": "));
  return keyArray(reviewed.images.at(f.image).id, findingKindName(f.kind), f.objects, triplet, axiom).dump();
}

bool DismissedFindings::contains(const Finding& f, const Dataset& reviewed) const {
  return m_keys.count(key(f, reviewed)) || (f.kind == FindingKind::Violation && m_keys.count(keyOf(f, reviewed, false)));
}

Result<DismissedFindings> DismissedFindings::read(const std::string& path) {
  std::string text;
  if (!readTextFile(path, text)) return makeFileError(path, readProblem(path));
  return parse(text, path);
}

Result<DismissedFindings> DismissedFindings::parse(const std::string& text, const std::string& path) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) return jsonSyntaxError(text, path);
  if (!j.is_object()) return makeFileError(path, "is not a JSON object of dismissed findings");
  if (!j.contains("format") || j["format"] != kFormat) return fieldError(path, "format", std::string("is not \"") + kFormat + "\"");
  if (!j.contains("version") || !j["version"].is_number_integer()) return fieldError(path, "version", "missing or not a whole number");
  if (j["version"].get<long long>() > kVersion)
    return fieldError(path, "version", "is " + std::to_string(j["version"].get<long long>()) + ", newer than this program reads (" + std::to_string(kVersion) + ")");
  if (!j.contains("dismissed") || !j["dismissed"].is_array()) return fieldError(path, "dismissed", "missing or not a list");
  DismissedFindings out;
  for (size_t i = 0; i < j["dismissed"].size(); ++i) {
    const nlohmann::json& e = j["dismissed"][i];
    const std::string at = "dismissed[" + std::to_string(i) + "]";
    if (!e.is_object()) return fieldError(path, at, "is not an object");
    if (!e.contains("image") || !e["image"].is_string()) return fieldError(path, at + ".image", "missing or not a string (an image id)");
    if (!e.contains("kind") || !e["kind"].is_string() || !parseFindingKind(e["kind"].get<std::string>()))
      return fieldError(path, at + ".kind", "missing or not a kind of finding");
    nlohmann::json objects = nlohmann::json::array(), triplet = nullptr, axiom = nullptr;
    if (e.contains("objects")) {
      if (!e["objects"].is_array()) return fieldError(path, at + ".objects", "is not a list of object indices");
      for (const auto& o : e["objects"])
        if (!o.is_number_integer() || o.get<long long>() < 0 || o.get<long long>() > 1'000'000'000)
          return fieldError(path, at + ".objects", "holds something that is not an object index");
      for (const auto& o : e["objects"]) objects.push_back(o.get<int>());
    }
    if (e.contains("triplet") && !e["triplet"].is_null()) {
      const nlohmann::json& t = e["triplet"];
      auto index = [](const nlohmann::json& v) { return v.is_number_integer() && v.get<long long>() >= 0 && v.get<long long>() <= 1'000'000'000; };
      if (!t.is_array() || t.size() != 3 || !index(t[0]) || !t[1].is_string() || !index(t[2]))
        return fieldError(path, at + ".triplet", "is not [subject index, predicate name, object index]");
      triplet = {t[0].get<int>(), t[1].get<std::string>(), t[2].get<int>()};
    }
    if (e.contains("axiom") && !e["axiom"].is_null()) {
      if (!e["axiom"].is_string()) return fieldError(path, at + ".axiom", "is not a string");
      axiom = e["axiom"];
    }
    out.m_keys.insert(keyArray(e["image"].get<std::string>(), e["kind"].get<std::string>(), objects, triplet, axiom).dump());
  }
  return out;
}

std::string DismissedFindings::json() const {
  std::string out = std::string("{\n \"format\": \"") + kFormat + "\",\n \"version\": " + std::to_string(kVersion) + ",\n \"dismissed\": [";
  bool first = true;
  for (const std::string& k : m_keys) {
    const nlohmann::json a = nlohmann::json::parse(k);
    nlohmann::json e{{"image", a[0]}, {"kind", a[1]}, {"objects", a[2]}};
    if (!a[3].is_null()) e["triplet"] = a[3];
    if (!a[4].is_null()) e["axiom"] = a[4];
    out += (first ? "\n  " : ",\n  ") + e.dump();
    first = false;
  }
  return out + (m_keys.empty() ? "]\n}\n" : "\n ]\n}\n");
}

Status DismissedFindings::write(const std::string& path) const { return writeFileAtomic(path, json()); }

ReviewReport DismissedFindings::without(const ReviewReport& report, const Dataset& reviewed, size_t* dropped) const {
  ReviewReport out;
  out.withModel = report.withModel;
  out.withProposals = report.withProposals;
  for (const Finding& f : report.findings)
    if (!contains(f, reviewed)) out.findings.push_back(f);
  if (dropped) *dropped = report.findings.size() - out.findings.size();
  poolImageScores(out, reviewed.images.size());
  return out;
}

}  // namespace ogsgg
