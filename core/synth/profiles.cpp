#include "core/synth/profiles.h"

#include "core/synth/vg_annotation.h"

#include <algorithm>
#include <map>

namespace ogsgg::synth {

const char* profileName(Profile p) {
  switch (p) {
    case Profile::VgLike: return "vg-like";
    case Profile::VgLikeClean: return "vg-like-clean";
    case Profile::TeresaLike: return "teresa-like";
  }
  return "?";
}

std::optional<Profile> parseProfile(const std::string& name) {
  for (Profile p : {Profile::VgLike, Profile::VgLikeClean, Profile::TeresaLike})
    if (name == profileName(p)) return p;
  return std::nullopt;
}

const std::vector<ClassInfo>& classesOf(Profile p) {
  static const std::vector<ClassInfo> teresa = {
      {"person", Kind::Person, 0.5, 1.7, 0.35, 0x3c5a99},     {"chair", Kind::Seat, 0.45, 0.9, 0.45, 0x8b5a2b},
      {"table", Kind::Surface, 1.2, 0.75, 0.8, 0xc8a165},     {"counter", Kind::Surface, 2.0, 0.9, 0.6, 0x9e9e9e},
      {"cup", Kind::Small, 0.09, 0.11, 0.09, 0xf0f0f0},       {"paper", Kind::Small, 0.22, 0.01, 0.3, 0xfafaf0},
      {"pen", Kind::Small, 0.15, 0.015, 0.015, 0x1a1a80},     {"food", Kind::Small, 0.2, 0.06, 0.2, 0xd2691e},
      {"camera", Kind::Small, 0.12, 0.08, 0.07, 0x202020},    {"appliance", Kind::Small, 0.5, 0.4, 0.4, 0xdcdcdc},
      {"window", Kind::Wall, 1.2, 1.2, 0.05, 0x9fd3f0},       {"door", Kind::Wall, 0.9, 2.1, 0.05, 0x7a4a24},
      {"entrance", Kind::Wall, 1.6, 2.3, 0.05, 0x5a5a5a},     {"whiteboard", Kind::Wall, 1.6, 1.0, 0.03, 0xffffff},
      {"plant", Kind::Floor, 0.5, 1.1, 0.5, 0x2e8b3a},        {"walking frame", Kind::Floor, 0.55, 0.85, 0.5, 0xb0b0c0},
  };
  static const std::vector<ClassInfo> clean = {
      // people
      {"man", Kind::Person, 0.5, 1.78, 0.35, 0x3c5a99}, {"woman", Kind::Person, 0.48, 1.65, 0.33, 0x9a3c6a},
      {"person", Kind::Person, 0.5, 1.7, 0.35, 0x4a6a5a}, {"boy", Kind::Person, 0.4, 1.3, 0.3, 0x3c8a99},
      {"girl", Kind::Person, 0.38, 1.25, 0.3, 0xb05a8a}, {"child", Kind::Person, 0.35, 1.1, 0.28, 0x6a8a3c},
      // furniture and surfaces
      {"chair", Kind::Seat, 0.45, 0.9, 0.45, 0x8b5a2b}, {"bench", Kind::Seat, 1.5, 0.8, 0.5, 0x6b4a2b},
      {"sofa", Kind::Seat, 1.9, 0.85, 0.9, 0x704060}, {"table", Kind::Surface, 1.2, 0.75, 0.8, 0xc8a165},
      {"desk", Kind::Surface, 1.4, 0.75, 0.7, 0xa07850}, {"counter", Kind::Surface, 2.0, 0.9, 0.6, 0x9e9e9e},
      {"shelf", Kind::Tall, 1.0, 1.8, 0.35, 0x8a6a4a}, {"cabinet", Kind::Tall, 0.9, 1.2, 0.5, 0x9a7a5a},
      {"bed", Kind::Surface, 1.6, 0.55, 2.0, 0xe0d0c0},
      // small things
      {"cup", Kind::Small, 0.09, 0.11, 0.09, 0xf0f0f0}, {"mug", Kind::Small, 0.1, 0.11, 0.1, 0xc04040},
      {"bottle", Kind::Small, 0.08, 0.3, 0.08, 0x3a8a3a}, {"glass", Kind::Small, 0.08, 0.14, 0.08, 0xd0e8f0},
      {"plate", Kind::Small, 0.26, 0.02, 0.26, 0xf8f8f8}, {"bowl", Kind::Small, 0.18, 0.08, 0.18, 0xe8d8b0},
      {"fork", Kind::Small, 0.18, 0.01, 0.02, 0xc0c0c0}, {"knife", Kind::Small, 0.2, 0.01, 0.02, 0xb0b0b0},
      {"paper", Kind::Small, 0.22, 0.01, 0.3, 0xfafaf0}, {"book", Kind::Small, 0.16, 0.04, 0.24, 0x7a2a2a},
      {"pen", Kind::Small, 0.15, 0.015, 0.015, 0x1a1a80}, {"phone", Kind::Small, 0.08, 0.01, 0.15, 0x151515},
      {"laptop", Kind::Small, 0.34, 0.23, 0.24, 0x505058}, {"food", Kind::Small, 0.2, 0.06, 0.2, 0xd2691e},
      {"pizza", Kind::Small, 0.3, 0.03, 0.3, 0xe0a040}, {"apple", Kind::Small, 0.08, 0.08, 0.08, 0xc02020},
      {"banana", Kind::Small, 0.18, 0.04, 0.05, 0xf0d040}, {"camera", Kind::Small, 0.12, 0.08, 0.07, 0x202020},
      {"bag", Kind::Small, 0.35, 0.3, 0.15, 0x6a3a1a}, {"box", Kind::Small, 0.35, 0.25, 0.3, 0xb08a50},
      {"vase", Kind::Small, 0.14, 0.3, 0.14, 0x4050b0}, {"lamp", Kind::Small, 0.3, 0.5, 0.3, 0xf0e0a0},
      {"clock", Kind::Wall, 0.35, 0.35, 0.05, 0xf0f0f0}, {"pillow", Kind::Small, 0.5, 0.15, 0.35, 0xd0b0d0},
      {"umbrella", Kind::Small, 0.9, 0.8, 0.9, 0x202060},
      // on walls
      {"window", Kind::Wall, 1.2, 1.2, 0.05, 0x9fd3f0}, {"door", Kind::Wall, 0.9, 2.1, 0.05, 0x7a4a24},
      {"picture", Kind::Wall, 0.7, 0.5, 0.03, 0xa05030}, {"curtain", Kind::Wall, 1.4, 1.8, 0.05, 0xb03030},
      {"sign", Kind::Wall, 0.6, 0.4, 0.03, 0x208040},
      // floor and outdoor things
      {"plant", Kind::Floor, 0.5, 1.1, 0.5, 0x2e8b3a}, {"tree", Kind::Tall, 2.5, 5.0, 2.5, 0x2a6a2a},
      {"pole", Kind::Tall, 0.15, 3.5, 0.15, 0x707070}, {"fence", Kind::Tall, 3.0, 1.1, 0.1, 0xa08060},
      {"building", Kind::Tall, 8.0, 9.0, 6.0, 0xb0a090}, {"car", Kind::Vehicle, 1.8, 1.45, 4.2, 0xa02020},
      {"bus", Kind::Vehicle, 2.5, 3.0, 10.0, 0xd0a020}, {"bike", Kind::Vehicle, 0.6, 1.0, 1.7, 0x2040a0},
      {"wheel", Kind::Small, 0.65, 0.65, 0.2, 0x181818}, {"street", Kind::Ground, 7.0, 0.01, 30.0, 0x505050},
      {"sidewalk", Kind::Ground, 2.5, 0.02, 30.0, 0xa0a0a0}, {"grass", Kind::Ground, 6.0, 0.01, 20.0, 0x4a9a3a},
      {"dog", Kind::Animal, 0.3, 0.6, 0.8, 0x8a6a3a}, {"cat", Kind::Animal, 0.2, 0.3, 0.45, 0x505050},
      {"horse", Kind::Animal, 0.6, 1.6, 2.2, 0x6a3a1a}, {"bird", Kind::Animal, 0.15, 0.15, 0.2, 0x303030},
      // clothing
      {"shirt", Kind::Clothing, 0.5, 0.6, 0.3, 0x3070c0}, {"hat", Kind::Clothing, 0.3, 0.15, 0.3, 0x202020},
      {"jacket", Kind::Clothing, 0.55, 0.7, 0.35, 0x404040}, {"shoe", Kind::Clothing, 0.12, 0.1, 0.28, 0x301a10},
      {"glasses", Kind::Clothing, 0.14, 0.05, 0.05, 0x101010},
  };
  // vg-like: the clean list (same indices) and 80 more: parts, clothing, backdrops, outdoor and indoor things.
  static const std::vector<ClassInfo> vg = [] {
    std::vector<ClassInfo> all = clean;
    const std::vector<ClassInfo> more = {
        // parts of people and animals (sizes are placeholders: parts take their size from the parent)
        {"head", Kind::Part, 0.2, 0.25, 0.2, 0xd8a888}, {"hair", Kind::Part, 0.2, 0.1, 0.2, 0x3a2a1a},
        {"face", Kind::Part, 0.16, 0.2, 0.05, 0xe0b090}, {"hand", Kind::Part, 0.08, 0.1, 0.05, 0xd8a080},
        {"arm", Kind::Part, 0.08, 0.6, 0.08, 0xc89070}, {"leg", Kind::Part, 0.12, 0.8, 0.12, 0x404060},
        {"ear", Kind::Part, 0.03, 0.06, 0.02, 0xd09878}, {"eye", Kind::Part, 0.03, 0.02, 0.01, 0x202020},
        {"nose", Kind::Part, 0.03, 0.05, 0.03, 0xd09070}, {"mouth", Kind::Part, 0.05, 0.02, 0.01, 0xa04040},
        {"neck", Kind::Part, 0.1, 0.08, 0.1, 0xd0a080}, {"finger", Kind::Part, 0.02, 0.06, 0.02, 0xd8a080},
        {"tail", Kind::Part, 0.05, 0.4, 0.05, 0x5a4a3a}, {"mane", Kind::Part, 0.15, 0.3, 0.3, 0x3a2a1a},
        // parts of vehicles, buildings, trees
        {"tire", Kind::Part, 0.6, 0.6, 0.2, 0x151515}, {"windshield", Kind::Part, 1.4, 0.5, 0.05, 0x90b0d0},
        {"headlight", Kind::Part, 0.2, 0.12, 0.05, 0xf0f0d0}, {"license plate", Kind::Part, 0.5, 0.12, 0.02, 0xf0f0f0},
        {"mirror", Kind::Part, 0.15, 0.12, 0.05, 0x606060}, {"roof", Kind::Part, 8.0, 1.0, 6.0, 0x8a3a2a},
        {"balcony", Kind::Part, 1.5, 0.8, 0.6, 0x707070}, {"awning", Kind::Part, 2.5, 0.4, 0.8, 0x3a7a3a},
        {"leaf", Kind::Part, 0.3, 0.3, 0.1, 0x3a8a2a}, {"branch", Kind::Part, 1.0, 0.2, 0.2, 0x5a3a1a},
        {"trunk", Kind::Part, 0.4, 2.0, 0.4, 0x5a3a1a},
        // clothing
        {"pants", Kind::Clothing, 0.4, 0.8, 0.3, 0x303050}, {"jeans", Kind::Clothing, 0.4, 0.8, 0.3, 0x3050a0},
        {"shorts", Kind::Clothing, 0.4, 0.35, 0.3, 0x806040}, {"coat", Kind::Clothing, 0.6, 0.9, 0.4, 0x5a4a3a},
        {"boot", Kind::Clothing, 0.12, 0.2, 0.28, 0x2a1a10}, {"sneaker", Kind::Clothing, 0.12, 0.1, 0.28, 0xe0e0e0},
        {"helmet", Kind::Clothing, 0.28, 0.2, 0.3, 0xc02020}, {"cap", Kind::Clothing, 0.25, 0.1, 0.28, 0x2040a0},
        {"glove", Kind::Clothing, 0.1, 0.12, 0.05, 0x303030}, {"tie", Kind::Clothing, 0.08, 0.4, 0.02, 0x802020},
        // backdrops and ground
        {"sky", Kind::Backdrop, 80, 30, 0.1, 0x9cc8ec}, {"cloud", Kind::Backdrop, 8, 3, 0.1, 0xf4f4f8},
        {"mountain", Kind::Backdrop, 30, 8, 0.1, 0x6a7a8a}, {"hill", Kind::Backdrop, 25, 4, 0.1, 0x5a8a4a},
        {"wall", Kind::Backdrop, 9, 3, 0.1, 0xe0d8c8}, {"ceiling", Kind::Backdrop, 9, 0.3, 0.1, 0xf0f0f0},
        {"floor", Kind::Ground, 8, 0.01, 8, 0x9a8a78}, {"tile", Kind::Ground, 1.2, 0.01, 1.2, 0xc0c0c0},
        {"water", Kind::Ground, 20, 0.01, 20, 0x3a6a9a}, {"sand", Kind::Ground, 10, 0.01, 8, 0xd8c890},
        {"snow", Kind::Ground, 10, 0.01, 8, 0xf4f4fa}, {"rock", Kind::Floor, 0.8, 0.5, 0.8, 0x808078},
        // outdoor things
        {"train", Kind::Vehicle, 3.0, 3.8, 20.0, 0x406080}, {"plane", Kind::Vehicle, 6, 1.8, 6, 0xe0e0e8},
        {"boat", Kind::Vehicle, 2.0, 1.2, 5.0, 0xf0f0f0}, {"motorcycle", Kind::Vehicle, 0.7, 1.1, 2.0, 0x202020},
        {"truck", Kind::Vehicle, 2.5, 3.2, 8.0, 0xd0d0d0}, {"elephant", Kind::Animal, 1.6, 3.0, 4.0, 0x8a8a8a},
        {"giraffe", Kind::Animal, 1.0, 5.0, 2.0, 0xd0a050}, {"zebra", Kind::Animal, 0.6, 1.4, 2.2, 0xe8e8e8},
        {"sheep", Kind::Animal, 0.5, 0.9, 1.2, 0xf0eee0}, {"cow", Kind::Animal, 0.7, 1.4, 2.2, 0x6a4a2a},
        {"bear", Kind::Animal, 0.9, 1.2, 1.8, 0x4a3020}, {"skateboard", Kind::Small, 0.2, 0.1, 0.8, 0x8a5a2a},
        {"surfboard", Kind::Small, 0.5, 0.08, 2.0, 0xf0d060}, {"kite", Kind::Small, 0.9, 0.9, 0.05, 0xe04040},
        {"flag", Kind::Small, 0.9, 0.6, 0.02, 0xc02030},
        // indoor things
        {"tv", Kind::Small, 1.0, 0.6, 0.1, 0x101010}, {"monitor", Kind::Small, 0.55, 0.4, 0.15, 0x1a1a1a},
        {"keyboard", Kind::Small, 0.45, 0.03, 0.15, 0x303030}, {"remote", Kind::Small, 0.05, 0.02, 0.18, 0x202020},
        {"sink", Kind::Small, 0.6, 0.2, 0.45, 0xe8e8e8}, {"toilet", Kind::Floor, 0.4, 0.75, 0.65, 0xf4f4f4},
        {"towel", Kind::Small, 0.4, 0.6, 0.03, 0x60a0d0}, {"faucet", Kind::Part, 0.1, 0.2, 0.15, 0xc0c0c8},
        {"drawer", Kind::Part, 0.4, 0.2, 0.4, 0x8a6a4a}, {"basket", Kind::Small, 0.4, 0.3, 0.3, 0xa08050},
        {"light", Kind::Small, 0.4, 0.3, 0.4, 0xf8f0c0}, {"board", Kind::Wall, 1.2, 0.9, 0.03, 0x306030},
        {"orange", Kind::Small, 0.08, 0.08, 0.08, 0xf09020}, {"vegetable", Kind::Small, 0.15, 0.08, 0.1, 0x40a040},
        {"napkin", Kind::Small, 0.2, 0.01, 0.2, 0xf8f8f8}, {"candle", Kind::Small, 0.05, 0.2, 0.05, 0xf0e8d0},
        {"spoon", Kind::Small, 0.16, 0.01, 0.03, 0xc0c0c0}, {"sandwich", Kind::Small, 0.14, 0.06, 0.12, 0xd0a060},
        {"cake", Kind::Small, 0.25, 0.12, 0.25, 0xf0d8c0}, {"donut", Kind::Small, 0.1, 0.04, 0.1, 0xc08040},
        {"carrot", Kind::Small, 0.15, 0.03, 0.03, 0xf07020}, {"newspaper", Kind::Small, 0.3, 0.01, 0.4, 0xe0e0d8},
    };
    all.insert(all.end(), more.begin(), more.end());
    return all;
  }();
  return p == Profile::TeresaLike ? teresa : p == Profile::VgLike ? vg : clean;
}

int classIndex(Profile p, const std::string& name) {
  const auto& list = classesOf(p);
  for (size_t i = 0; i < list.size(); ++i)
    if (list[i].name == name) return static_cast<int>(i);
  return -1;
}

namespace {

const std::map<Rel, std::vector<std::string>>& vgWordings() {
  static const std::map<Rel, std::vector<std::string>> w = {
      {Rel::OnTopOf, {"on", "on", "on", "on top of", "laying on", "sitting on", "resting on"}},
      {Rel::Below, {"under", "below", "beneath"}},
      {Rel::InFrontOf, {"in front of"}},
      {Rel::Behind, {"behind"}},
      {Rel::NextTo, {"next to", "beside", "by"}},
      {Rel::Near, {"near", "near", "near", "against"}},
      {Rel::Holding, {"holding", "holding", "carrying", "holds"}},
      {Rel::SittingOn, {"sitting on", "sitting in", "on"}},
      {Rel::SittingAt, {"sitting at", "at"}},
      {Rel::Wearing, {"wearing", "wearing", "wears", "in"}},
      {Rel::Has, {"has", "has", "with", "have"}},
      {Rel::In, {"in", "inside"}},
      {Rel::With, {"with"}},
      {Rel::Riding, {"riding", "on"}},
      {Rel::ParkedOn, {"parked on", "on"}},
      {Rel::StandingOn, {"standing on", "standing on", "on", "walking on"}},
      {Rel::AttachedTo, {"attached to", "of", "on"}},
      {Rel::LookingAt, {"looking at", "watching"}},
      {Rel::Eating, {"eating"}},
      {Rel::HangingOn, {"hanging on", "mounted on", "on"}},
  };
  return w;
}

}  // namespace

const std::vector<std::string>& predicatesOf(Profile p) {
  static const std::vector<std::string> teresa = {"on top of", "below", "in front of", "behind", "next to", "holding", "sitting at", "sitting on"};
  static const std::vector<std::string> vg = [] {
    std::vector<std::string> out;
    for (const auto& [rel, words] : vgWordings())
      for (const std::string& w : words)
        if (std::find(out.begin(), out.end(), w) == out.end()) out.push_back(w);
    return out;
  }();
  return p == Profile::VgLike ? vgSggPredicates() : p == Profile::VgLikeClean ? vg : teresa;
}

const std::vector<std::string>& wordingsOf(Profile p, Rel r) {
  static const std::map<Rel, std::vector<std::string>> teresa = {
      {Rel::OnTopOf, {"on top of"}}, {Rel::Below, {"below"}},   {Rel::InFrontOf, {"in front of"}}, {Rel::Behind, {"behind"}},
      {Rel::NextTo, {"next to"}},    {Rel::Holding, {"holding"}}, {Rel::SittingAt, {"sitting at"}}, {Rel::SittingOn, {"sitting on"}}};
  static const std::vector<std::string> none;
  if (p == Profile::VgLike) return vgWordingNames(r);
  const auto& table = p == Profile::VgLikeClean ? vgWordings() : teresa;
  auto it = table.find(r);
  return it == table.end() ? none : it->second;
}

}  // namespace ogsgg::synth
