#pragma once
// Draws a synthetic scene as a 640x480 image: class-specific shapes, colours and textures, light
// falling off with depth, painted back to front. Deterministic: the same scene gives the same bytes.

#include <string>
#include <vector>

#include "core/synth/scene_generator.h"
#include "core/util/result.h"

namespace ogsgg::synth {

/** PNG bytes of the scene; with `withBoxes`, the annotated boxes and "class n" labels drawn on top. */
Result<std::vector<unsigned char>> renderPng(const SynthScene& scene, Profile profile, bool withBoxes = false);
Status writePng(const SynthScene& scene, Profile profile, const std::string& path, bool withBoxes = false);
/** Images 0..n-1 of a generator drawn to dir/<id>.png in parallel (the folder is created); names the folder on failure. */
Status writePngs(const SceneGenerator& gen, size_t n, const std::string& dir, const RunOptions& run = {}, bool withBoxes = false);

}  // namespace ogsgg::synth
