#pragma once
// The two synthetic profiles' vocabularies: a VG-like source (many classes, indoor and outdoor, VG-style
// predicates with aliases) and a TERESA-like robot world (the classes and 8 predicates of teresa.owl).

#include <string>
#include <vector>

#include "core/synth/world.h"

namespace ogsgg::synth {

enum class Profile { VgLike, TeresaLike };
const char* profileName(Profile p);

/** Relations the geometry decides, before wording. */
enum class Rel {
  OnTopOf, Below, InFrontOf, Behind, NextTo, Holding, SittingOn, SittingAt,  // teresa's eight
  Wearing, Has, In, Near, With, Riding, ParkedOn, StandingOn, AttachedTo, LookingAt, Eating, HangingOn, Count
};

const std::vector<ClassInfo>& classesOf(Profile p);
int classIndex(Profile p, const std::string& name);  // -1 if absent

/** The predicate vocabulary of a profile. */
const std::vector<std::string>& predicatesOf(Profile p);
/** The wordings a relation may be annotated with (VG-like: aliases; TERESA-like: the ontology's label). */
const std::vector<std::string>& wordingsOf(Profile p, Rel r);

}  // namespace ogsgg::synth
