#pragma once
// The standard library of fishbone: the geometry builtins (generators, load, the resampling
// method, profiles, stitch, metrics) registered into the language's builtin table, and the
// modules written in .fish (stdlib/*.fish), embedded into the binary.

#include <memory>

#include "lang/builtins.h"
#include "lang/modules.h"

namespace fishbone::stdlib {

// Meshes: generators with exact reference surfaces, load, noise (metrics).
lang::BuiltinModule mesh_module();
// The method: backbone, cut, snap, untangle, trajectory and its criteria, resample, smooth,
// stitch.
lang::BuiltinModule method_module();

// Feature modeling: profile elements, profile, reshape (the generic profiles are in
// stdlib/profiles.fish).
lang::BuiltinModule profile_module();

// Finding features: features(mesh, ...) (geom/features/features.h).
lang::BuiltinModule feature_module();

// Pictures with overlays and framing: picture(mesh, show = [...], around = p, radius = r).
lang::BuiltinModule picture_module();

// The language's core module plus every stdlib module, each through with_argument_errors
// (stdlib/builtin_support.h): a geom::ArgumentError is an error at the argument it names.
std::unique_ptr<lang::BuiltinTable> make_builtins();

// The embedded .fish modules ("profiles", ...): `use "profiles"`.
lang::MapModuleProvider embedded_modules();

}  // namespace fishbone::stdlib
