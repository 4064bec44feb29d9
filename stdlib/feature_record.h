#pragma once
// Detected features (geom/features/features.h) as language values: the records `features(mesh)`
// returns, `save ... to "x.json"` and `fishbone features --json` write, the table people read,
// and the editable repair script `fishbone features --fish` writes (docs/features.md).

#include <map>
#include <string>
#include <vector>

#include "geom/features/features.h"
#include "lang/value.h"

namespace fishbone::stdlib {

// One record per feature, in rank order. Distances that are infinite (no other feature beside
// it) are written as the mesh's bounding-box diagonal `size`, so every field is a number.
lang::Value features_value(const std::vector<geom::Feature>& features, double size);

// One aligned line per feature: number, kind, length, angle, radius, ends, room.
std::string features_text(const std::vector<geom::Feature>& features);

// A .fish script that repairs every feature of the mesh at `mesh_path` (as written in the
// script, relative to the script's folder), one binding per feature, each stitched into the
// previous result (stdlib/repair.fish). `arguments` are the options of the `features` call
// that found them (", min_angle = 60"), so that the script finds the same list. A feature in
// `skipped` (its index to why its repair failed) is written commented out, with the reason, and
// its binding passes the previous result on unchanged. A feature in `trimmed` (its index to why
// its repair with mitred corner ends failed) is repaired with `mitred = false`: its grid stops
// short of its corners (stdlib/repair.fish), after a comment with the reason.
std::string repair_script(const std::string& mesh_path, const std::string& arguments,
                          const std::vector<geom::Feature>& features,
                          const std::map<std::size_t, std::string>& skipped = {},
                          const std::map<std::size_t, std::string>& trimmed = {});

}  // namespace fishbone::stdlib
