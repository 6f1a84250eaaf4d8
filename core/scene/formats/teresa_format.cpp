#include "core/scene/formats/teresa_format.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "core/util/atomic_file.h"
#include "core/util/text.h"

namespace ogsgg {
namespace {

namespace fs = std::filesystem;

fs::path folderOf(const std::string& path) { return fs::is_directory(path) ? fs::path(path) : fs::path(path).parent_path(); }

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    out.push_back(line);
  }
  return out;
}

std::vector<std::string> words(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  std::string w;
  while (in >> w) out.push_back(w);
  return out;
}

bool parseDouble(const std::string& s, double& v) {
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size();
}

bool parseInt(const std::string& s, int& v) {
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size();
}

std::string noSpaces(const std::string& name) {
  std::string out;
  for (char c : name)
    if (c != ' ') out.push_back(c);
  return out;
}

std::string formatNumber(double v) {
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}

}  // namespace

bool TeresaFormat::canRead(const std::string& path) const {
  if (fs::is_directory(path)) return fs::exists(fs::path(path) / "labels.txt");
  return fs::path(path).filename() == "labels.txt";
}

Result<Dataset> TeresaFormat::read(const std::string& path, const DatasetReadOptions&) const {
  const fs::path dir = folderOf(path);
  const std::string labelsPath = (dir / "labels.txt").string();
  std::string text;
  if (!readTextFile(labelsPath, text)) return makeFileError(labelsPath, readProblem(labelsPath));
  if (const size_t bad = invalidUtf8At(text); bad != std::string::npos)
    return makeFileError(labelsPath, "is not UTF-8 text (a byte that is not UTF-8 at offset " + std::to_string(bad) + ")", lineOfOffset(text, bad));
  Dataset ds;
  std::map<std::string, int> byKey;  // class name matching key -> id
  int lineNo = 0;
  for (const std::string& raw : lines(text)) {
    ++lineNo;
    const std::string name = trim(raw);
    if (name.empty()) return makeFileError(labelsPath, "empty class name (every line is a class id)", lineNo);
    if (ds.classes.find(name)) return makeFileError(labelsPath, "repeats the class \"" + name + "\"", lineNo);
    if (!byKey.emplace(matchKey(name), ds.classes.size()).second)
      return makeFileError(labelsPath, "\"" + name + "\" is written like an earlier class; relations.txt could not tell them apart", lineNo);
    ds.classes.add(name);
  }
  if (ds.classes.size() == 0) return makeFileError(labelsPath, "holds no class names");

  std::vector<fs::path> imageFiles;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".txt" && e.path().filename() != "labels.txt" &&
        e.path().filename() != "relations.txt")
      imageFiles.push_back(e.path());
  // Natural order of ids (2 before 10, img9 before img10): the folder stores none.
  std::sort(imageFiles.begin(), imageFiles.end(), [](const fs::path& a, const fs::path& b) { return naturalLess(a.stem().string(), b.stem().string()); });
  std::map<std::string, size_t> imageIndex;
  for (const fs::path& file : imageFiles) {
    SceneGraph g;
    g.id = file.stem().string();
    g.width = kTeresaWidth;
    g.height = kTeresaHeight;
    if (!readTextFile(file.string(), text)) return makeFileError(file.string(), readProblem(file.string()));
    lineNo = 0;
    for (const std::string& line : lines(text)) {
      ++lineNo;
      const auto w = words(line);
      if (w.empty()) continue;
      int cls;
      double v[4];
      if (w.size() != 5 || !parseInt(w[0], cls) || !parseDouble(w[1], v[0]) || !parseDouble(w[2], v[1]) || !parseDouble(w[3], v[2]) ||
          !parseDouble(w[4], v[3]))
        return makeFileError(file.string(), "expected a YOLO line \"class xc yc w h\"", lineNo);
      if (cls < 0 || cls >= ds.classes.size())
        return makeFileError(file.string(), "class id " + std::to_string(cls) + " is outside the " + std::to_string(ds.classes.size()) +
                                                " classes of labels.txt", lineNo);
      for (double x : v)
        if (!std::isfinite(x) || std::abs(x) > 1e3)  // normalised: a few image sizes off the frame at most
          return makeFileError(file.string(), "YOLO values must be finite normalised numbers (within ±1000)", lineNo);
      if (v[2] <= 0 || v[3] <= 0) return makeFileError(file.string(), "box width and height must be positive", lineNo);
      // Micro-pixel rounding removes the float noise of normalised coordinates (80.00000000000001 -> 80).
      auto px = [](double x) { return std::round(x * 1e6) / 1e6; };
      Box b{px((v[0] - v[2] / 2) * g.width), px((v[1] - v[3] / 2) * g.height), px(v[2] * g.width), px(v[3] * g.height)};
      if (const std::string why = boxProblem(b); !why.empty()) return makeFileError(file.string(), why, lineNo);
      g.objects.push_back({cls, b});
    }
    imageIndex[g.id] = ds.images.size();
    ds.images.push_back(std::move(g));
  }

  const std::string relPath = (dir / "relations.txt").string();
  if (!fs::exists(relPath)) return ds;  // boxes only: a set not yet annotated with relations
  if (!readTextFile(relPath, text)) return makeFileError(relPath, readProblem(relPath));
  if (const size_t bad = invalidUtf8At(text); bad != std::string::npos)
    return makeFileError(relPath, "is not UTF-8 text (a byte that is not UTF-8 at offset " + std::to_string(bad) + ")", lineOfOffset(text, bad));
  SceneGraph* current = nullptr;
  // Object `Class#n` of the current image: the n-th object of that class in the image's file order.
  auto objectOf = [&](const std::string& token, int line, int& out) -> Status {
    const size_t hash = token.rfind('#');
    int n = 0;
    if (hash == std::string::npos || !parseInt(token.substr(hash + 1), n))
      return makeFileError(relPath, "\"" + token + "\" is not an object reference Class#n", line);
    auto it = byKey.find(matchKey(token.substr(0, hash)));
    if (it == byKey.end()) return makeFileError(relPath, "class \"" + token.substr(0, hash) + "\" is not in labels.txt", line);
    if (n < 1) return makeFileError(relPath, "\"" + token + "\": objects are numbered from 1", line);
    int seen = 0;
    for (size_t i = 0; i < current->objects.size(); ++i)
      if (current->objects[i].cls == it->second && ++seen == n) {
        out = static_cast<int>(i);
        return okStatus();
      }
    return makeFileError(relPath, "image " + current->id + " has " + std::to_string(seen) + " object(s) of class " +
                                      ds.classes.name(it->second) + ", not " + std::to_string(n),
                         line);
  };
  lineNo = 0;
  for (const std::string& line : lines(text)) {
    ++lineNo;
    const auto w = words(line);
    if (w.empty()) continue;
    if (w.size() == 1) {
      auto it = imageIndex.find(w[0]);
      if (it == imageIndex.end()) return makeFileError(relPath, "image " + w[0] + " has no " + w[0] + ".txt in the folder", lineNo);
      current = &ds.images[it->second];
      continue;
    }
    if (!current) return makeFileError(relPath, "a relation before any image id line", lineNo);
    if (w.size() < 3) return makeFileError(relPath, "expected \"Class#n predicate words Class#m\"", lineNo);
    int s = -1, o = -1;
    if (auto st = objectOf(w.front(), lineNo, s); !st) return st.error();
    if (auto st = objectOf(w.back(), lineNo, o); !st) return st.error();
    std::vector<std::string> middle(w.begin() + 1, w.end() - 1);
    const int p = ds.predicates.add(join(middle, " "));
    current->addTriplet({s, p, o});
  }
  return ds;
}

Status TeresaFormat::write(const Dataset& dataset, const std::string& path) const {
  const fs::path dir = fs::path(path).filename() == "labels.txt" ? fs::path(path).parent_path() : fs::path(path);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return makeFileError(dir.string(), "cannot create the folder: " + ec.message());
  std::map<std::string, int> keys;
  std::string labels;
  for (int c = 0; c < dataset.classes.size(); ++c) {
    if (!keys.emplace(matchKey(dataset.classes.name(c)), c).second)
      return makeFileError(dir.string(), "classes \"" + dataset.classes.name(keys[matchKey(dataset.classes.name(c))]) + "\" and \"" +
                                             dataset.classes.name(c) + "\" would be the same name in relations.txt");
    labels += dataset.classes.name(c) + "\n";
  }
  std::string relations;
  for (const SceneGraph& g : dataset.images) {
    if (g.id.empty() || g.id.find_first_of("/ \t") != std::string::npos)
      return makeFileError(dir.string(), "image id \"" + g.id + "\" cannot be a TERESA file name");
    std::string boxes;
    for (const SceneObject& o : g.objects) {
      const double w = g.width, h = g.height;
      boxes += std::to_string(o.cls) + " " + formatNumber((o.box.x + o.box.w / 2) / w) + " " + formatNumber((o.box.y + o.box.h / 2) / h) +
               " " + formatNumber(o.box.w / w) + " " + formatNumber(o.box.h / h) + "\n";
    }
    if (auto s = writeFileAtomic((dir / (g.id + ".txt")).string(), boxes); !s) return s;
    if (g.triplets.empty()) continue;
    relations += g.id + "\n";
    auto ref = [&](int object) {
      int n = 0;
      for (int i = 0; i <= object; ++i) n += g.objects[static_cast<size_t>(i)].cls == g.objects[static_cast<size_t>(object)].cls;
      return noSpaces(dataset.classes.name(g.objects[static_cast<size_t>(object)].cls)) + "#" + std::to_string(n);
    };
    for (const Triplet& t : g.triplets) relations += ref(t.s) + " " + dataset.predicates.name(t.p) + " " + ref(t.o) + "\n";
  }
  if (auto s = writeFileAtomic((dir / "labels.txt").string(), labels); !s) return s;
  return writeFileAtomic((dir / "relations.txt").string(), relations);
}

}  // namespace ogsgg
