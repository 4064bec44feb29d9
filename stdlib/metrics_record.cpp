#include "stdlib/metrics_record.h"

#include <fmt/format.h>
#include <numbers>

namespace fishbone::stdlib {
namespace {

using lang::Record;
using lang::Value;

Value count(std::size_t n) {
  return Value(static_cast<double>(n));
}

Value numbers(const auto& values) {
  lang::List list;
  list.reserve(values.size());
  for (auto v : values) list.emplace_back(static_cast<double>(v));
  return Value::list(std::move(list));
}

Record hausdorff_side(const geom::HausdorffResult& side) {
  return Record{{"max", side.max}, {"mean", side.mean}, {"samples", count(side.samples)}};
}

}  // namespace

Record to_record(const geom::Statistics& s) {
  return Record{{"count", count(s.count)},
                {"mean", s.mean},
                {"rms", s.rms},
                {"std_dev", s.std_dev},
                {"min", s.min},
                {"median", s.median},
                {"max", s.max}};
}

Record to_record(const geom::Histogram& histogram) {
  return Record{{"lower", histogram.lower},
                {"upper", histogram.upper},
                {"counts", numbers(histogram.counts)}};
}

Record to_record(const geom::NoiseMetrics& noise) {
  return Record{{"faces", count(noise.faces)},
                {"degenerate_faces", count(noise.degenerate_faces)},
                {"normal_jump", Value::record(to_record(noise.normal_jump))},
                {"normal_jump_histogram", Value::record(to_record(noise.normal_jump_histogram))},
                {"mean_curvature", Value::record(to_record(noise.mean_curvature))},
                {"normal_noise", noise.normal_noise},
                {"roughness", noise.roughness}};
}

Record to_record(const geom::QualityMetrics& quality) {
  return Record{{"degenerate_faces", count(quality.degenerate_faces)},
                {"min_angle_degrees", Value::record(to_record(quality.min_angle_degrees))},
                {"aspect_ratio", Value::record(to_record(quality.aspect_ratio))}};
}

Record to_record(const geom::ReferenceMetrics& reference) {
  return Record{
      {"normal_deviation_degrees", Value::record(to_record(reference.normal_deviation_degrees))},
      {"vertex_distance", Value::record(to_record(reference.vertex_distance))},
      {"relative_mean_distance", reference.relative_mean_distance},
      {"relative_max_distance", reference.relative_max_distance}};
}

Record to_record(const geom::HausdorffDistance& hausdorff) {
  return Record{{"a_to_b", Value::record(hausdorff_side(hausdorff.a_to_b))},
                {"b_to_a", Value::record(hausdorff_side(hausdorff.b_to_a))},
                {"max", hausdorff.max}};
}

Record to_record(const geom::MeshCounts& counts) {
  return Record{{"vertices", count(counts.vertices)},
                {"faces", count(counts.faces)},
                {"edges", count(counts.edges)},
                {"boundary_edges", count(counts.boundary_edges)},
                {"degenerate_faces", count(counts.degenerate_faces)}};
}

Record to_record(const geom::MeshMetrics& metrics) {
  Record record{{"counts", Value::record(to_record(metrics.counts))},
                {"noise", Value::record(to_record(metrics.noise))},
                {"quality", Value::record(to_record(metrics.quality))}};
  if (metrics.reference) record.set("reference", Value::record(to_record(*metrics.reference)));
  if (metrics.hausdorff) record.set("hausdorff", Value::record(to_record(*metrics.hausdorff)));
  return record;
}

Record to_record(const geom::ValidationReport& r) {
  return Record{{"vertices", r.vertices},
                {"faces", r.faces},
                {"edges", r.edges},
                {"boundary_loops", r.boundary_loops},
                {"boundary_loop_edges", numbers(r.boundary_loop_edges)},
                {"components", r.components},
                {"euler_characteristic", r.euler_characteristic},
                {"genus", r.genus},
                {"closed", r.closed},
                {"manifold", r.manifold},
                {"degenerate_faces", r.degenerate_faces},
                {"non_manifold_edges", r.non_manifold_edges},
                {"non_manifold_vertices", r.non_manifold_vertices},
                {"isolated_vertices", r.isolated_vertices},
                {"faces_dropped", r.faces_dropped},
                {"vertex_copies", r.vertex_copies},
                {"repaired", r.repaired}};
}

namespace {
constexpr double degrees_per_radian = 180.0 / std::numbers::pi;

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
                      m.counts.vertices, m.counts.faces, m.counts.edges, m.counts.boundary_edges);
  text += statistics_line("normal jump", m.noise.normal_jump, degrees_per_radian, " deg");
  text += statistics_line("mean curvature H", m.noise.mean_curvature, degrees_per_radian, " deg");
  text += fmt::format("{:<22} {:.6g} deg ({:.6g} rad)\n", "normal noise (std H)",
                      m.noise.normal_noise * degrees_per_radian, m.noise.normal_noise);
  text += fmt::format("{:<22} {:.6g} deg\n", "roughness", m.noise.roughness * degrees_per_radian);
  text += statistics_line("min angle", m.quality.min_angle_degrees, 1.0, " deg");
  text += statistics_line("aspect ratio", m.quality.aspect_ratio, 1.0, "");
  if (m.reference) {
    text += statistics_line("normal deviation", m.reference->normal_deviation_degrees, 1.0, " deg");
    text += statistics_line("vertex distance", m.reference->vertex_distance, 1.0, "");
  }
  if (m.hausdorff)
    text +=
        fmt::format("{:<22} {:.6g} (a->b max {:.6g} mean {:.6g}; b->a max {:.6g} mean {:.6g})\n",
                    "hausdorff", m.hausdorff->max, m.hausdorff->a_to_b.max,
                    m.hausdorff->a_to_b.mean, m.hausdorff->b_to_a.max, m.hausdorff->b_to_a.mean);
  return text;
}

namespace {

Record side_record(const geom::SideDistance& side) {
  return Record{
      {"samples", count(side.samples)}, {"mean", side.mean}, {"rms", side.rms}, {"max", side.max}};
}

Record region_record(const geom::RegionComparison& region) {
  const geom::AngleError& a = region.angle;
  const geom::DistanceError& d = region.distance;
  return Record{{"faces", count(region.faces)},
                {"reference_faces", count(region.reference_faces)},
                {"angle_degrees", Value::record(Record{{"faces", count(a.faces)},
                                                       {"area", a.area},
                                                       {"mean", a.mean},
                                                       {"rms", a.rms},
                                                       {"max", a.max},
                                                       {"within_fraction", a.within_fraction}})},
                {"distance", Value::record(Record{
                                 {"to_reference", Value::record(side_record(d.to_reference))},
                                 {"from_reference", Value::record(side_record(d.from_reference))},
                                 {"mean", d.mean},
                                 {"rms", d.rms},
                                 {"max", d.max},
                                 {"relative_mean", d.relative_mean},
                                 {"relative_rms", d.relative_rms},
                                 {"relative_max", d.relative_max}})}};
}

std::string region_line(std::string_view label, const geom::RegionComparison& r, double threshold) {
  return fmt::format(
      "{:<22} {} faces: angle mean {:.6g} deg rms {:.6g} max {:.6g}, {:.4g}% within {:.3g} deg; "
      "distance mean {:.6g} rms {:.6g} max {:.6g} ({:.6g} of the diagonal)\n",
      label, r.faces, r.angle.mean, r.angle.rms, r.angle.max, 100 * r.angle.within_fraction,
      threshold, r.distance.mean, r.distance.rms, r.distance.max, r.distance.relative_max);
}

}  // namespace

Record to_record(const geom::Comparison& c) {
  Record record{
      {"diagonal", c.diagonal},
      {"band_width", c.band_width},
      {"angle_threshold_degrees", c.angle_threshold_degrees},
      {"reference_normals", std::string(geom::reference_normals_name(c.reference_normals))}};
  if (c.reference_normals == geom::CompareOptions::ReferenceNormals::smooth)
    record.set("smooth_angle_degrees", c.smooth_angle_degrees);
  record.set("sharp_edges", count(c.sharp_edges));
  record.set("whole", Value::record(region_record(c.whole)));
  record.set("band", Value::record(region_record(c.band)));
  return record;
}

std::string comparison_text(const geom::Comparison& c) {
  const std::string label = c.reference_normals == geom::CompareOptions::ReferenceNormals::smooth
                                ? fmt::format("against smooth ref {:.3g}", c.smooth_angle_degrees)
                                : std::string("against reference");
  return region_line(label, c.whole, c.angle_threshold_degrees) +
         region_line(fmt::format("band {:.4g}", c.band_width), c.band, c.angle_threshold_degrees) +
         fmt::format("{:<22} {} sharp reference edges\n", "", c.sharp_edges);
}

std::string validation_text(const geom::ValidationReport& r) {
  return fmt::format("{:<22} {} components, {} boundary loops, genus {}, {}{}\n", "topology",
                     r.components, r.boundary_loops, r.genus, r.closed ? "closed" : "open",
                     r.manifold ? ", manifold" : ", NOT manifold");
}

}  // namespace fishbone::stdlib
