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

// Whether either end of f has a mitre plane (FeatureEnd::mitre).
bool mitred(const geom::Feature& f);

// Whether f is open with at least one free end (FeatureEnd::corner false).
bool free_ended(const geom::Feature& f);

// How the written script repairs a feature whose repair with mitred corner ends at its own
// half-width (and up to its free ends: `free_ends = true`, where it has one) failed when
// `fishbone features --fish` tried it (`why`: that repair's error, or for `skipped` the error of
// the last repair tried); every fallback stops a half-width short of the free ends:
//  - free_ends_trimmed: as found (mitred where it has a mitred end), stopping short of its free
//    ends (tried first, only for a feature with a free end);
//  - tangents_outside: a crease as found (mitred where it has a mitred end), its sharpened
//    middle reaching 0.75 x the half-width from the crest (`inner = 0.75`; outer_inner) instead
//    of the default sharp_inner of stdlib/repair.fish: the tangents are read farther out;
//  - narrower: still mitred, on a grid of 0.7 x the feature's half-width (`width = 0.7 *
//    found[i].width`: the fan's ribs cross farther out);
//  - narrowest: the same on a grid of 0.5 x the half-width, where 0.7 x failed too (tried only
//    where that half-width is at least 1.5 spacings, the least the detector gives);
//  - short_of_corners: without `mitred = true`, the grid stops short of its corners;
//  - skipped: commented out, its binding passing the previous result on unchanged.
enum class Fallback {
  free_ends_trimmed,
  tangents_outside,
  narrower,
  narrowest,
  short_of_corners,
  skipped
};
struct FallbackRepair {
  Fallback how = Fallback::skipped;
  std::string why;
};

// The half-width factors of Fallback::narrower and Fallback::narrowest.
inline constexpr double narrower_width = 0.7;
inline constexpr double narrowest_width = 0.5;
// The inner fraction of Fallback::tangents_outside (sharpen's `inner`).
inline constexpr double outer_inner = 0.75;

// A .fish script that repairs every feature of the mesh at `mesh_path` (as written in the
// script, relative to the script's folder), one binding per feature, each stitched into the
// previous result (stdlib/repair.fish). `arguments` are the options of the `features` call
// that found them (", min_angle = 60"), so that the script finds the same list. A feature with
// a mitred end is repaired with `mitred = true`, one with a free end with `free_ends = true`; one
// in `fallbacks` as its entry says, after a comment with the reason. Where features meet at
// corners, the result's corner points are then rebuilt (`repaired = sharpen_corners(repaired_N,
// found)`), or, with `corners_error` (why that failed when the script was tried), that line is
// written commented out after the reason.
std::string repair_script(const std::string& mesh_path, const std::string& arguments,
                          const std::vector<geom::Feature>& features,
                          const std::map<std::size_t, FallbackRepair>& fallbacks = {},
                          const std::string& corners_error = "");

}  // namespace fishbone::stdlib
