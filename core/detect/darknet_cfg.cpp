#include "core/detect/darknet_cfg.h"

#include <charconv>
#include <map>
#include <set>
#include <vector>

#include "core/util/text.h"

namespace ogsgg {
namespace {

struct Section {
  std::string type;  // "convolutional", without the brackets
  int line = 0;
  std::map<std::string, std::pair<std::string, int>> values;  // key -> (value, line)
};

// Keys OpenCV's importer reads as numbers, with the range it can work with.
struct Range {
  long long lo, hi;
};
const std::map<std::string, std::map<std::string, Range>>& integerKeys() {
  static const std::map<std::string, std::map<std::string, Range>> keys{
      {"net", {{"width", {1, 8192}}, {"height", {1, 8192}}, {"channels", {1, 64}}, {"batch", {1, 1 << 16}}, {"subdivisions", {1, 1 << 16}}}},
      {"convolutional",
       {{"filters", {1, 32768}}, {"size", {1, 64}}, {"stride", {1, 64}}, {"pad", {0, 1}}, {"padding", {0, 64}}, {"groups", {1, 32768}},
        {"dilation", {1, 16}}, {"batch_normalize", {0, 1}}}},
      {"maxpool", {{"size", {1, 64}}, {"stride", {1, 64}}, {"padding", {0, 64}}}},
      {"avgpool", {}},
      {"upsample", {{"stride", {1, 32}}}},
      {"reorg", {{"stride", {1, 32}}}},
      {"yolo", {{"classes", {1, 100000}}, {"num", {1, 1000}}}},
      {"region", {{"classes", {1, 100000}}, {"num", {1, 1000}}, {"coords", {4, 4}}}},
      {"route", {{"groups", {1, 64}}, {"group_id", {0, 63}}}},
      {"shortcut", {}},
  };
  return keys;
}

bool parseInteger(std::string_view s, long long& v) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size() && !s.empty();
}
bool parseReal(std::string_view s, double& v) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size() && !s.empty() && v == v;
}

std::vector<std::string> splitList(const std::string& value) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    const size_t comma = value.find(',', start);
    out.push_back(trim(std::string_view(value).substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace

Status checkDarknetCfg(const std::string& file, std::string_view text) {
  std::vector<Section> sections;
  int lineNo = 0;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string line = trim(text.substr(start, end - start));
    start = end + 1;
    ++lineNo;
    if (line.empty() || line[0] == '#' || line[0] == ';') {
      if (end == text.size()) break;
      continue;
    }
    if (line[0] == '[') {
      if (line.back() != ']' || line.size() < 3) return makeFileError(file, "\"" + printable(line, 60) + "\" is not a [section] line", lineNo);
      sections.push_back({line.substr(1, line.size() - 2), lineNo, {}});
      if (sections.back().type == "network") sections.back().type = "net";
    } else {
      const size_t eq = line.find('=');
      if (eq == std::string::npos) return makeFileError(file, "\"" + printable(line, 60) + "\" is neither a [section] nor key=value", lineNo);
      if (sections.empty()) return makeFileError(file, "key=value before the first section; a .cfg starts with [net]", lineNo);
      sections.back().values[trim(std::string_view(line).substr(0, eq))] = {trim(std::string_view(line).substr(eq + 1)), lineNo};
    }
    if (end == text.size()) break;
  }
  if (sections.empty() || sections.front().type != "net") return makeFileError(file, "the first section must be [net] (the input size)", sections.empty() ? 1 : sections.front().line);
  if (sections.size() < 2) return makeFileError(file, "has no layer after [net]", sections.front().line);

  std::vector<int> channels;  // each layer's output channels, −1 where we do not follow them
  int netChannels = 3;
  for (size_t k = 0; k < sections.size(); ++k) {
    const Section& s = sections[k];
    const int layer = static_cast<int>(k) - 1;  // [net] is not a layer
    const std::string where = "[" + s.type + "]" + (layer >= 0 ? " (layer " + std::to_string(layer) + ")" : "");
    if (k > 0 && s.type == "net") return makeFileError(file, "a second [net]: a .cfg has one, first", s.line);
    std::map<std::string, long long> ints;
    if (auto known = integerKeys().find(s.type); known != integerKeys().end()) {
      for (const auto& [key, range] : known->second) {
        auto it = s.values.find(key);
        if (it == s.values.end()) continue;
        long long v = 0;
        const auto& [value, at] = it->second;
        if (!parseInteger(value, v)) return makeFileError(file, where + " " + key + "=" + printable(value, 40) + ": not a whole number", at);
        if (v < range.lo || v > range.hi)
          return makeFileError(file, where + " " + key + "=" + value + ": must be from " + std::to_string(range.lo) + " to " + std::to_string(range.hi), at);
        ints[key] = v;
      }
    }
    auto get = [&](const std::string& key, long long fallback) { return ints.count(key) ? ints[key] : fallback; };
    auto lineOf = [&](const std::string& key) { return s.values.count(key) ? s.values.at(key).second : s.line; };
    const int previous = layer > 0 ? channels[static_cast<size_t>(layer - 1)] : netChannels;
    // A layer index as [route] layers= and [shortcut] from= give it: negative is relative to this layer.
    auto layerIndex = [&](const std::string& key, const std::string& item, int& out) -> Status {
      long long v = 0;
      if (!parseInteger(item, v)) return makeFileError(file, where + " " + key + "=" + printable(item, 40) + ": not a whole number", lineOf(key));
      const long long absolute = v < 0 ? layer + v : v;
      if (absolute < 0 || absolute >= layer)
        return makeFileError(file, where + " " + key + "=" + item + ": names no earlier layer (there are " + std::to_string(layer) + " before this one)", lineOf(key));
      out = static_cast<int>(absolute);
      return okStatus();
    };
    int out = previous;
    if (s.type == "net") {
      netChannels = static_cast<int>(get("channels", 3));
      continue;
    } else if (s.type == "convolutional") {
      const long long filters = get("filters", 1), groups = get("groups", 1);
      if (filters % groups != 0)
        return makeFileError(file, where + " groups=" + std::to_string(groups) + ": does not divide filters=" + std::to_string(filters), lineOf("groups"));
      if (previous > 0 && previous % groups != 0)
        return makeFileError(file, where + " groups=" + std::to_string(groups) + ": does not divide the " + std::to_string(previous) + " input channels", lineOf("groups"));
      out = static_cast<int>(filters);
    } else if (s.type == "route") {
      auto it = s.values.find("layers");
      if (it == s.values.end() || it->second.first.empty()) return makeFileError(file, where + " has no layers=", s.line);
      int sum = 0;
      for (const std::string& item : splitList(it->second.first)) {
        int index = 0;
        if (Status st = layerIndex("layers", item, index); !st) return st;
        const int c = channels[static_cast<size_t>(index)];
        sum = sum < 0 || c < 0 ? -1 : sum + c;
      }
      const long long groups = get("groups", 1), id = get("group_id", 0);
      if (id >= groups) return makeFileError(file, where + " group_id=" + std::to_string(id) + ": must be below groups=" + std::to_string(groups), lineOf("group_id"));
      out = sum < 0 || groups == 1 ? sum : (sum % groups ? -1 : sum / static_cast<int>(groups));
    } else if (s.type == "shortcut") {
      auto it = s.values.find("from");
      if (it == s.values.end()) return makeFileError(file, where + " has no from=", s.line);
      for (const std::string& item : splitList(it->second.first)) {
        int index = 0;
        if (Status st = layerIndex("from", item, index); !st) return st;
      }
    } else if (s.type == "yolo" || s.type == "region") {
      std::vector<double> anchors;
      if (auto it = s.values.find("anchors"); it != s.values.end())
        for (const std::string& item : splitList(it->second.first)) {
          double v = 0;
          if (!parseReal(item, v) || v < 0)
            return makeFileError(file, where + " anchors: \"" + printable(item, 40) + "\" is not a number of 0 or more", it->second.second);
          anchors.push_back(v);
        }
      if (anchors.size() % 2) return makeFileError(file, where + " anchors: " + std::to_string(anchors.size()) + " numbers, not (width, height) pairs", lineOf("anchors"));
      const long long pairs = static_cast<long long>(anchors.size() / 2);
      const long long num = get("num", pairs);
      if (num != pairs)
        return makeFileError(file, where + " num=" + std::to_string(num) + ", but anchors= gives " + std::to_string(pairs) + " (width, height) pairs", lineOf("num"));
      if (s.type == "yolo") {
        std::vector<long long> mask;
        if (auto it = s.values.find("mask"); it != s.values.end())
          for (const std::string& item : splitList(it->second.first)) {
            long long v = 0;
            if (!parseInteger(item, v)) return makeFileError(file, where + " mask=" + printable(it->second.first, 40) + ": \"" + printable(item, 20) + "\" is not a whole number", it->second.second);
            if (v < 0 || v >= pairs)
              return makeFileError(file, where + " mask: anchor " + item + " does not exist (anchors= gives " + std::to_string(pairs) + ", numbered from 0)", it->second.second);
            mask.push_back(v);
          }
        if (mask.empty() && pairs == 0) return makeFileError(file, where + " has no anchors", s.line);
      } else if (pairs == 0) {
        return makeFileError(file, where + " has no anchors", s.line);
      }
    } else if (s.type == "reorg" || s.type == "upsample" || s.type == "maxpool" || s.type == "avgpool" || s.type == "dropout" || s.type == "softmax") {
      out = s.type == "reorg" ? -1 : previous;
    } else {
      out = -1;  // a layer type we do not follow: OpenCV says whether it knows it
    }
    channels.push_back(out);
  }
  return okStatus();
}

}  // namespace ogsgg
