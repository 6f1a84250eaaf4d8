#pragma once
// The synthetic profiles' vocabularies: a VG-like source shaped like VG-SGG (150 classes indoors and
// outdoors, parts and clothing, VG-SGG's 50 predicates with its long tail; issue 20), the earlier clean
// VG-like source (70 classes, 39 aliases of the robot's relations), and a TERESA-like robot world (the
// classes and 8 predicates of teresa.owl).

#include <optional>
#include <string>
#include <vector>

#include "core/synth/world.h"

namespace ogsgg::synth {

enum class Profile { VgLike, TeresaLike, VgLikeClean };
const char* profileName(Profile p);
/** "vg-like", "vg-like-clean", "teresa-like"; nullopt for anything else. */
std::optional<Profile> parseProfile(const std::string& name);
/** Both VG-like profiles (a source world: streets and rooms, sparse annotation). */
inline bool isVgLike(Profile p) { return p != Profile::TeresaLike; }

/** Relations the geometry decides, before wording. */
enum class Rel {
  OnTopOf, Below, InFrontOf, Behind, NextTo, Holding, SittingOn, SittingAt,  // teresa's eight
  Wearing, Has, In, Near, With, Riding, ParkedOn, StandingOn, AttachedTo, LookingAt, Eating, HangingOn,
  PartOf, Above,  // vg-like only
  Count
};

const std::vector<ClassInfo>& classesOf(Profile p);
int classIndex(Profile p, const std::string& name);  // -1 if absent

/** The predicate vocabulary of a profile. */
const std::vector<std::string>& predicatesOf(Profile p);
/** The wordings a relation may be annotated with (vg-like-clean: aliases, repeated by weight; TERESA-like: the
 *  ontology's label). vg-like words its relations in core/synth/vg_annotation.cpp, with VG-SGG's frequencies. */
const std::vector<std::string>& wordingsOf(Profile p, Rel r);

}  // namespace ogsgg::synth
