#include "stdlib/metrics_json.h"

#include <fmt/format.h>

namespace fishbone::stdlib {

void write_json(JsonWriter& json, const geom::Statistics& s) {
  json.begin_object();
  json.key("count").value(s.count);
  json.key("mean").value(s.mean);
  json.key("rms").value(s.rms);
  json.key("std_dev").value(s.std_dev);
  json.key("min").value(s.min);
  json.key("median").value(s.median);
  json.key("max").value(s.max);
  json.end_object();
}

void write_json(JsonWriter& json, const geom::Histogram& histogram) {
  json.begin_object();
  json.key("lower").value(histogram.lower);
  json.key("upper").value(histogram.upper);
  json.key("counts").begin_array();
  for (std::size_t count : histogram.counts) json.value(count);
  json.end_array();
  json.end_object();
}

void write_json(JsonWriter& json, const geom::NoiseMetrics& noise) {
  json.begin_object();
  json.key("faces").value(noise.faces);
  json.key("degenerate_faces").value(noise.degenerate_faces);
  json.key("normal_jump");
  write_json(json, noise.normal_jump);
  json.key("normal_jump_histogram");
  write_json(json, noise.normal_jump_histogram);
  json.key("mean_curvature");
  write_json(json, noise.mean_curvature);
  json.key("normal_noise").value(noise.normal_noise);
  json.key("roughness").value(noise.roughness);
  json.end_object();
}

void write_json(JsonWriter& json, const geom::QualityMetrics& quality) {
  json.begin_object();
  json.key("degenerate_faces").value(quality.degenerate_faces);
  json.key("min_angle_degrees");
  write_json(json, quality.min_angle_degrees);
  json.key("aspect_ratio");
  write_json(json, quality.aspect_ratio);
  json.end_object();
}

void write_json(JsonWriter& json, const geom::ReferenceMetrics& reference) {
  json.begin_object();
  json.key("normal_deviation_degrees");
  write_json(json, reference.normal_deviation_degrees);
  json.key("vertex_distance");
  write_json(json, reference.vertex_distance);
  json.key("relative_mean_distance").value(reference.relative_mean_distance);
  json.key("relative_max_distance").value(reference.relative_max_distance);
  json.end_object();
}

namespace {
void write_hausdorff_side(JsonWriter& json, const geom::HausdorffResult& side) {
  json.begin_object();
  json.key("max").value(side.max);
  json.key("mean").value(side.mean);
  json.key("samples").value(side.samples);
  json.end_object();
}
}  // namespace

void write_json(JsonWriter& json, const geom::HausdorffDistance& hausdorff) {
  json.begin_object();
  json.key("a_to_b");
  write_hausdorff_side(json, hausdorff.a_to_b);
  json.key("b_to_a");
  write_hausdorff_side(json, hausdorff.b_to_a);
  json.key("max").value(hausdorff.max);
  json.end_object();
}

void write_json(JsonWriter& json, const geom::MeshCounts& counts) {
  json.begin_object();
  json.key("vertices").value(counts.vertices);
  json.key("faces").value(counts.faces);
  json.key("edges").value(counts.edges);
  json.key("boundary_edges").value(counts.boundary_edges);
  json.key("degenerate_faces").value(counts.degenerate_faces);
  json.end_object();
}

void write_json(JsonWriter& json, const geom::MeshMetrics& metrics) {
  json.begin_object();
  json.key("counts");
  write_json(json, metrics.counts);
  json.key("noise");
  write_json(json, metrics.noise);
  json.key("quality");
  write_json(json, metrics.quality);
  if (metrics.reference) {
    json.key("reference");
    write_json(json, *metrics.reference);
  }
  if (metrics.hausdorff) {
    json.key("hausdorff");
    write_json(json, *metrics.hausdorff);
  }
  json.end_object();
}

void write_json(JsonWriter& json, const geom::ValidationReport& report) {
  json.begin_object();
  json.key("vertices").value(report.vertices);
  json.key("faces").value(report.faces);
  json.key("edges").value(report.edges);
  json.key("boundary_loops").value(report.boundary_loops);
  json.key("boundary_loop_edges").begin_array();
  for (int edges : report.boundary_loop_edges) json.value(edges);
  json.end_array();
  json.key("components").value(report.components);
  json.key("euler_characteristic").value(report.euler_characteristic);
  json.key("genus").value(report.genus);
  json.key("closed").value(report.closed);
  json.key("manifold").value(report.manifold);
  json.key("degenerate_faces").value(report.degenerate_faces);
  json.key("non_manifold_edges").value(report.non_manifold_edges);
  json.key("non_manifold_vertices").value(report.non_manifold_vertices);
  json.key("isolated_vertices").value(report.isolated_vertices);
  json.key("faces_dropped").value(report.faces_dropped);
  json.key("vertex_copies").value(report.vertex_copies);
  json.key("repaired").value(report.repaired);
  json.end_object();
}

namespace {
constexpr double degrees_per_radian = 180.0 / 3.14159265358979323846;

std::string statistics_line(std::string_view label, const geom::Statistics& s, double scale,
                            std::string_view unit) {
  return fmt::format("{:<22} mean {:.6g}{} std {:.6g}{} min {:.6g}{} max {:.6g}{} (n = {})\n",
                     label, s.mean * scale, unit, s.std_dev * scale, unit, s.min * scale, unit,
                     s.max * scale, unit, s.count);
}
}  // namespace

std::string metrics_text(const geom::MeshMetrics& m) {
  std::string text;
  text += fmt::format("{:<22} {} vertices, {} faces, {} edges ({} on the boundary)\n", "mesh",
                      m.counts.vertices, m.counts.faces, m.counts.edges,
                      m.counts.boundary_edges);
  text += statistics_line("normal jump", m.noise.normal_jump, degrees_per_radian, " deg");
  text += statistics_line("mean curvature H", m.noise.mean_curvature, degrees_per_radian, " deg");
  text += fmt::format("{:<22} {:.6g} deg ({:.6g} rad)\n", "normal noise (std H)",
                      m.noise.normal_noise * degrees_per_radian, m.noise.normal_noise);
  text += fmt::format("{:<22} {:.6g} deg\n", "roughness", m.noise.roughness * degrees_per_radian);
  text += statistics_line("min angle", m.quality.min_angle_degrees, 1.0, " deg");
  text += statistics_line("aspect ratio", m.quality.aspect_ratio, 1.0, "");
  if (m.reference) {
    text += statistics_line("normal deviation", m.reference->normal_deviation_degrees, 1.0,
                            " deg");
    text += statistics_line("vertex distance", m.reference->vertex_distance, 1.0, "");
  }
  if (m.hausdorff)
    text += fmt::format("{:<22} {:.6g} (a->b max {:.6g} mean {:.6g}; b->a max {:.6g} mean {:.6g})\n",
                        "hausdorff", m.hausdorff->max, m.hausdorff->a_to_b.max,
                        m.hausdorff->a_to_b.mean, m.hausdorff->b_to_a.max,
                        m.hausdorff->b_to_a.mean);
  return text;
}

std::string validation_text(const geom::ValidationReport& r) {
  return fmt::format("{:<22} {} components, {} boundary loops, genus {}, {}{}\n", "topology",
                     r.components, r.boundary_loops, r.genus, r.closed ? "closed" : "open",
                     r.manifold ? ", manifold" : ", NOT manifold");
}

}  // namespace fishbone::stdlib
