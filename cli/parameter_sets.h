#pragma once
// Design variants for `fishbone run`: --sweep lists and parameter-set files.
//
//  --sweep radius=0.2,0.3,0.4   one variant per value; several --sweep give the product, the
//                               first --sweep varying slowest. A value is a fish expression;
//                               commas inside brackets or quotes do not split.
//  -p variants.json [-P name]   parameter sets in OpenSCAD's file format:
//                               {"fileFormatVersion": "1", "parameterSets": {"name": {"radius":
//                               "0.4"}}} A string value is the fish expression as written ("0.4",
//                               "\"text\"", "(1, 2, 3)"); a number or a boolean stands for itself.
//                               -P picks one set; without -P every set is a variant.

#include <string>
#include <vector>

#include "lang/limits.h"

namespace fishbone::cli {

struct Variant {
  std::string name;  // the folder of its outputs: "radius=0.2" or the set's name
  std::vector<std::string> assignments;  // "name=value", in the order given
};

// The product of the sweeps; throws InputError for a malformed sweep and for a product of more
// than `limits.variants` variants (counted before any is made).
std::vector<Variant> sweep_variants(const std::vector<std::string>& sweeps,
                                    const lang::ResourceLimits& limits = {});

// The sets of a parameter-set file (all of them, or the one named `only`); throws InputError
// for an unreadable or malformed file (nested deeper than `limits.json_depth`: an error, not a
// deep recursion), more than `limits.variants` sets, or an unknown set name.
std::vector<Variant> parameter_set_variants(const std::string& path, const std::string& only,
                                            const lang::ResourceLimits& limits = {});

// The same for the file's text already in memory (`path` names it in messages). Reads no file,
// so it can be tested and fuzzed alone (fuzz/parameter_sets_fuzz.cpp).
std::vector<Variant> parameter_sets_from_text(const std::string& text, const std::string& path,
                                              const std::string& only,
                                              const lang::ResourceLimits& limits = {});

// A name usable as a folder: characters other than letters, digits and . , = + - _ become '_'.
std::string folder_name(const std::string& text);

}  // namespace fishbone::cli
