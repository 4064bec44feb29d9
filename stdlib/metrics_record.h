#pragma once
// Metrics and validation reports as language records (lang::Record): the form `report` prints,
// `save ... to "x.json"` and `fishbone metrics --json` write. The field names are the struct field
// names of geom/metrics/metrics.h and geom/mesh/validate.h (docs/metrics.md is the contract).

#include <string>

#include "geom/mesh/validate.h"
#include "geom/metrics/compare.h"
#include "geom/metrics/metrics.h"
#include "lang/value.h"

namespace fishbone::stdlib {

lang::Record to_record(const geom::Statistics& statistics);
lang::Record to_record(const geom::Histogram& histogram);
lang::Record to_record(const geom::NoiseMetrics& noise);
lang::Record to_record(const geom::QualityMetrics& quality);
lang::Record to_record(const geom::ReferenceMetrics& reference);
lang::Record to_record(const geom::HausdorffDistance& hausdorff);
lang::Record to_record(const geom::MeshCounts& counts);
lang::Record to_record(const geom::MeshMetrics& metrics);
lang::Record to_record(const geom::ValidationReport& report);
lang::Record to_record(const geom::Comparison& comparison);

// A few aligned lines for people: counts, topology, normal jumps, normal noise, roughness,
// quality (angles in degrees).
std::string metrics_text(const geom::MeshMetrics& metrics);
std::string validation_text(const geom::ValidationReport& report);
// The comparison against a reference mesh: the whole mesh and the band, a line each.
std::string comparison_text(const geom::Comparison& comparison);

}  // namespace fishbone::stdlib
