#pragma once
// The colours of inspection, in one place: an object's colour (its box in the studio, its node in every
// scene graph drawing) and the colour of each kind of edge, for the studio, the SVG and DOT exports and
// the experiment report alike.

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>

namespace ogsgg {

struct Rgb {
  int r = 0, g = 0, b = 0;
  std::string hex() const {
    char s[8];
    std::snprintf(s, sizeof s, "#%02x%02x%02x", r & 0xff, g & 0xff, b & 0xff);
    return s;
  }
  /** HSL lightness in 0..255, as Qt's QColor::lightness. */
  int lightness() const { return (std::max({r, g, b}) + std::min({r, g, b})) / 2; }
};

/** Object i's colour (ten colours, repeating). */
inline Rgb objectColor(int object) {
  static constexpr std::array<Rgb, 10> kPalette{{{31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {214, 39, 40}, {148, 103, 189},
                                                {140, 86, 75}, {227, 119, 194}, {127, 127, 127}, {188, 189, 34}, {23, 190, 207}}};
  return kPalette[static_cast<size_t>(object < 0 ? -object : object) % kPalette.size()];
}

/** What an edge of a drawn scene graph is. Pruned: in the baseline, removed by OG-SGG. */
enum class EdgeKind { Matched, Unmatched, Implied, Pruned };

inline Rgb edgeColor(EdgeKind kind) {
  switch (kind) {
    case EdgeKind::Matched: return {44, 154, 44};
    case EdgeKind::Implied: return {122, 122, 122};
    case EdgeKind::Pruned: return {230, 126, 34};
    case EdgeKind::Unmatched: break;
  }
  return {192, 57, 43};
}

}  // namespace ogsgg
