#pragma once
// Scene layouts: where things stand, what rests on what, who sits and holds. One function per profile.

#include <random>

#include "core/synth/profiles.h"
#include "core/synth/world.h"

namespace ogsgg::synth {

World teresaLayout(std::mt19937& rng);
/** vg-like and vg-like-clean: a room or a street; vg-like adds parts, clothing, backdrops and more things (vg_details.cpp). */
World vgLayout(std::mt19937& rng, Profile profile);
/** vg-like's additions to a clean layout, before projection. */
void addVgDetails(World& world, std::mt19937& rng);

/** Adds an object of a profile class at centre-bottom (x, y, z), its size jittered around the class's. */
int place(World& world, Profile profile, const std::string& cls, double x, double y, double z, std::mt19937& rng, double scale = 1.0);

}  // namespace ogsgg::synth
