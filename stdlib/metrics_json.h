#pragma once
// Metrics and validation reports as JSON and as readable text. The JSON field names are the
// struct field names of geom/metrics.h and geom/validate.h (docs/metrics.md is the contract).

#include <string>

#include "geom/metrics.h"
#include "geom/validate.h"
#include "stdlib/json_writer.h"

namespace fishbone::stdlib {

void write_json(JsonWriter& json, const geom::Statistics& statistics);
void write_json(JsonWriter& json, const geom::Histogram& histogram);
void write_json(JsonWriter& json, const geom::NoiseMetrics& noise);
void write_json(JsonWriter& json, const geom::QualityMetrics& quality);
void write_json(JsonWriter& json, const geom::ReferenceMetrics& reference);
void write_json(JsonWriter& json, const geom::HausdorffDistance& hausdorff);
void write_json(JsonWriter& json, const geom::MeshCounts& counts);
void write_json(JsonWriter& json, const geom::MeshMetrics& metrics);
void write_json(JsonWriter& json, const geom::ValidationReport& report);

// A few aligned lines: counts, topology, normal jumps, normal noise, roughness, quality.
std::string metrics_text(const geom::MeshMetrics& metrics);
std::string validation_text(const geom::ValidationReport& report);

}  // namespace fishbone::stdlib
