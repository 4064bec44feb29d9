#include "stdlib/objects.h"

#include "stdlib/builtin_support.h"

#include <fmt/format.h>

namespace fishbone::stdlib {

using lang::Record;
using lang::Value;

namespace {
Value count(std::size_t n) {
  return Value(static_cast<double>(n));
}
Value numbers(const std::vector<double>& values) {
  return Value::list(lang::List(values.begin(), values.end()));
}
// Per-rib records of ribs (or of a grid's rows): one record a rib, fields in the same order.
Value rib_records(const geom::Ribs& ribs) {
  lang::List list;
  list.reserve(ribs.ribs.size());
  for (std::size_t i = 0; i < ribs.ribs.size(); ++i) {
    const geom::Rib& rib = ribs.ribs[i];
    lang::List u, points;
    for (const geom::RibPoint& point : rib.points) {
      u.push_back(Value(point.u));
      points.push_back(point_value(point.position));
    }
    list.push_back(Value::record(Record{{"t", i < ribs.stations.size() ? ribs.stations[i].t : 0.0},
                                        {"station", point_value(rib.station)},
                                        {"normal", point_value(rib.plane.normal)},
                                        {"closed", rib.closed},
                                        {"length", rib.length()},
                                        {"u", Value::list(std::move(u))},
                                        {"points", Value::list(std::move(points))}}));
  }
  return Value::list(std::move(list));
}
}  // namespace

MeshObject::MeshObject(std::shared_ptr<const geom::Mesh> mesh, geom::ReferencePtr reference,
                       std::string origin, std::vector<Region> regions)
    : mesh_(std::move(mesh)),
      reference_(std::move(reference)),
      origin_(std::move(origin)),
      regions_(std::move(regions)) {}

MeshObject::MeshObject(std::shared_ptr<const MeshObject> target,
                       std::shared_ptr<const geom::StitchPlan> plan,
                       std::shared_ptr<const GridObject> grid)
    : pending_(std::make_shared<const Pending>(Pending{std::move(target), plan})),
      origin_("stitch") {
  regions_.push_back(Region{std::move(grid), plan->patch_faces()});
}

MeshObject::~MeshObject() {
  // The last holder of a mesh it built: the mesh goes back to the target as a spare. The mesh was
  // made non-const (build_stitch), so it may be changed once nothing else can see it.
  if (!built_from_ || mesh_.use_count() != 1) return;
  const auto target = built_from_->target.lock();
  if (target == nullptr) return;
  target->spare_ = std::make_unique<Spare>(
      Spare{std::const_pointer_cast<geom::Mesh>(std::move(mesh_)), std::move(built_from_->plan)});
}

namespace {
// Whether build_stitch(target, a) and build_stitch(target, b) differ in the new points' positions
// only: the same removed faces, number of new points and triangles give the same layout
// (geom/stitch/mesh_edit.h: it is a function of those), which is checked too.
bool same_shape(const geom::StitchPlan& a, const geom::StitchPlan& b) {
  const geom::ReplacedMesh &x = a.layout, &y = b.layout;
  return a.edit.removed == b.edit.removed && a.edit.new_points.size() == b.edit.new_points.size() &&
         a.edit.new_triangles == b.edit.new_triangles && x.new_vertices == y.new_vertices &&
         x.new_faces == y.new_faces && x.vertex_count == y.vertex_count &&
         x.edge_count == y.edge_count && x.face_count == y.face_count &&
         x.vertices.changes == y.vertices.changes && x.edges.changes == y.edges.changes &&
         x.faces.changes == y.faces.changes;
}
}  // namespace

std::shared_ptr<geom::Mesh> MeshObject::take_spare(const geom::StitchPlan& plan) const {
  if (spare_ == nullptr) return nullptr;
  std::unique_ptr<Spare> spare = std::move(spare_);
  if (!same_shape(*spare->plan, plan)) return nullptr;  // another variant's: dropped
  return std::move(spare->mesh);
}

const geom::Mesh& MeshObject::mesh() const {
  if (mesh_ == nullptr) {
    const MeshObject& target = *pending_->target;
    const geom::StitchPlan& plan = *pending_->plan;
    const geom::Mesh& target_mesh = target.mesh();
    if (std::shared_ptr<geom::Mesh> spare = target.take_spare(plan)) {
      // The spare is build_stitch(target, an edit of this shape): only the new points differ.
      for (std::size_t k = 0; k < plan.edit.new_points.size(); ++k)
        if (const geom::VertexHandle v = plan.layout.new_vertices[k]; v.is_valid())
          spare->set_point(v, plan.edit.new_points[k]);
      mesh_ = std::move(spare);
      recycled_ = true;
    } else {
      mesh_ = std::shared_ptr<geom::Mesh>(geom::build_stitch(target_mesh, plan));
    }
    built_from_ = Origin{pending_->target, pending_->plan};
    pending_.reset();  // the target and the plan are not needed any more
  }
  return *mesh_;
}

std::size_t MeshObject::vertex_count() const {
  return pending_ != nullptr ? pending_->plan->layout.vertex_count : mesh_->n_vertices();
}

std::size_t MeshObject::face_count() const {
  return pending_ != nullptr ? pending_->plan->layout.face_count : mesh_->n_faces();
}

const geom::MeshIdentity& MeshObject::identity() const {
  if (!identity_) identity_ = geom::identify(mesh());
  return *identity_;
}

std::string MeshObject::describe() const {
  return fmt::format("<mesh {}: {} vertices, {} faces>", origin_, vertex_count(), face_count());
}

std::optional<Record> MeshObject::to_record() const {
  const geom::Mesh& m = mesh();
  const geom::Bounds box = geom::bounds(m);
  return Record{{"vertices", count(m.n_vertices())},  {"faces", count(m.n_faces())},
                {"edges", count(m.n_edges())},        {"bounds_min", point_value(box.min)},
                {"bounds_max", point_value(box.max)}, {"origin", origin_}};
}

const Region* MeshObject::region_of(const GridObject& grid) const {
  for (const auto& region : regions_)
    if (region.grid.get() == &grid) return &region;
  return nullptr;
}

std::optional<geom::FaceNeighbourhood> MeshObject::patch_neighbourhood(
    const GridObject& grid) const {
  const Region* region = region_of(grid);
  if (region == nullptr) return std::nullopt;
  // The same bits either way (geom/stitch/mesh_edit.h, new_faces_neighbourhood).
  if (pending_ != nullptr)
    return geom::new_faces_neighbourhood(pending_->target->mesh(), pending_->plan->edit,
                                         pending_->plan->layout, pending_->plan->patch_from);
  return geom::face_neighbourhood(mesh(), region->faces);
}

std::string BackboneObject::describe() const {
  return fmt::format("<{}backbone through {} points, length {:.6g}>",
                     backbone_.closed() ? "closed " : "", backbone_.points().size(),
                     backbone_.length());
}

std::optional<Record> BackboneObject::to_record() const {
  lang::List points;
  for (const auto& p : backbone_.points()) points.push_back(point_value(p));
  // A closed backbone's end is its start (position wraps; the end is the same point).
  Record record{{"length", backbone_.length()},
                {"start", point_value(backbone_.position(0))},
                {"end", point_value(backbone_.position(backbone_.length()))},
                {"points", Value::list(std::move(points))},
                {"closed", backbone_.closed()}};
  if (snapped_) record.set("snap", Value::record(*snapped_));
  return record;
}

std::string RibsObject::describe() const {
  return fmt::format("<ribs: {} ribs, reach {:.6g}>", ribs_.ribs.size(), ribs_.reach);
}

std::optional<Record> RibsObject::to_record() const {
  std::size_t closed = 0;
  double shortest = ribs_.ribs.empty() ? 0 : ribs_.ribs.front().length();
  for (const auto& rib : ribs_.ribs) {
    closed += rib.closed ? 1 : 0;
    shortest = std::min(shortest, rib.length());
  }
  Record record{{"count", count(ribs_.ribs.size())},
                {"closed", count(closed)},
                {"loop", ribs_.loop},
                {"reach", ribs_.reach},
                {"shortest", shortest}};
  if (untangled_) record.set("untangle", Value::record(*untangled_));
  record.set("rib", rib_records(ribs_));
  return record;
}

std::string TrajectoryObject::describe() const {
  return fmt::format("<trajectory {} over {} ribs>", trajectory_.criterion, trajectory_.u.size());
}

std::optional<Record> TrajectoryObject::to_record() const {
  lang::List points;
  for (const geom::Vec3& p : geom::trajectory_points(ribs_->ribs(), trajectory_))
    points.push_back(point_value(p));
  return Record{{"criterion", trajectory_.criterion},
                {"u", numbers(trajectory_.u)},
                {"points", Value::list(std::move(points))}};
}

std::string_view origin_name(GridOrigin origin) {
  switch (origin) {
    case GridOrigin::resample:
      return "resample";
    case GridOrigin::smooth:
      return "smooth";
    case GridOrigin::reshape:
      return "reshape";
  }
  return "resample";
}

std::string GridObject::describe() const {
  return fmt::format("<grid ({}): {} ribs x {} samples>", origin_name(origin_), grid_.rib_count,
                     grid_.sample_count);
}

std::optional<Record> GridObject::to_record() const {
  Record record{{"ribs", count(grid_.rib_count)},
                {"samples", count(grid_.sample_count)},
                {"ring", grid_.ring},
                {"loop", grid_.loop},
                {"origin", std::string(origin_name(origin_))},
                {"surface", std::string(geom::grid_surface_name(grid_.surface))}};
  if (grid_.surface == geom::GridSurface::smooth) {
    lang::List ribs;
    for (const std::size_t i : grid_.fit.fallback_ribs()) ribs.push_back(count(i));
    record.set("fit", Value::record(Record{{"radius", grid_.fit.radius},
                                           {"fitted", count(grid_.fit.fitted)},
                                           {"fallbacks", count(grid_.fit.fallback_count())},
                                           {"fallback_ribs", Value::list(std::move(ribs))}}));
  }
  // The samples, one record a rib: its station parameter and station, the samples' u on the
  // source rib and their points (a reshaped grid's points are the edited ones).
  lang::List rows;
  rows.reserve(grid_.rib_count);
  for (std::size_t i = 0; i < grid_.rib_count; ++i) {
    lang::List u, points;
    for (std::size_t j = 0; j < grid_.sample_count; ++j) {
      u.push_back(Value(grid_.at(i, j).u));
      points.push_back(point_value(grid_.at(i, j).position));
    }
    rows.push_back(Value::record(
        Record{{"t", i < grid_.t.size() ? grid_.t[i] : 0.0},
               {"station",
                point_value(i < grid_.stations.size() ? grid_.stations[i] : geom::Vec3(0, 0, 0))},
               {"u", Value::list(std::move(u))},
               {"points", Value::list(std::move(points))}}));
  }
  record.set("rib", Value::list(std::move(rows)));
  if (profile_) {
    lang::List elements;
    for (const ProfileSummary::Element& e : profile_->elements) {
      Record element{{"kind", e.kind},
                     {"first_column", count(e.first_column)},
                     {"last_column", count(e.last_column)},
                     {"length_min", e.length_min},
                     {"length_max", e.length_max}};
      if (e.kind == "arc") {
        element.set("radius_min", e.radius_min);
        element.set("radius_max", e.radius_max);
        element.set("turn_min", e.turn_min);
        element.set("turn_max", e.turn_max);
      }
      elements.push_back(Value::record(std::move(element)));
    }
    record.set("profile", Value::record(Record{{"name", profile_->name},
                                               {"ribs", count(profile_->ribs)},
                                               {"elements", Value::list(std::move(elements))}}));
  }
  return record;
}

std::string MetricsObject::describe() const {
  return fmt::format("<metrics of {}: normal noise {:.6g}>", region_, metrics_.noise.normal_noise);
}

// A flat record (one row per figure in `report` tables; the same fields in JSON): the figures of
// docs/metrics.md that a design variant is compared by. `fishbone metrics --json` gives the rest.
std::optional<Record> MetricsObject::to_record() const {
  const geom::MeshMetrics& m = metrics_;
  Record record{{"region", region_}, {"faces", count(m.noise.faces)}};
  // The headline of a grid's region: measured at the grid's points, before and after alike.
  if (spread_) {
    record.set("sample_normal_spread_degrees", spread_->rms_degrees);
    record.set("sample_normal_spread_max_degrees", spread_->max_degrees);
    record.set("sample_points", count(spread_->points));
  }
  const Record figures{{"normal_noise", m.noise.normal_noise},
                       {"roughness", m.noise.roughness},
                       {"normal_jump_mean", m.noise.normal_jump.mean},
                       {"normal_jump_std_dev", m.noise.normal_jump.std_dev},
                       {"normal_jump_min", m.noise.normal_jump.min},
                       {"normal_jump_max", m.noise.normal_jump.max},
                       {"mean_curvature_mean", m.noise.mean_curvature.mean},
                       {"min_angle_degrees", m.quality.min_angle_degrees.min},
                       {"aspect_ratio_max", m.quality.aspect_ratio.max}};
  for (const auto& [name, value] : figures.fields()) record.set(name, value);
  if (m.reference) {
    record.set("normal_deviation_degrees_mean", m.reference->normal_deviation_degrees.mean);
    record.set("normal_deviation_degrees_max", m.reference->normal_deviation_degrees.max);
    record.set("vertex_distance_mean", m.reference->vertex_distance.mean);
    record.set("vertex_distance_max", m.reference->vertex_distance.max);
  }
  if (along_) {
    record.set("along_feature_variation", along_->column_spread_mean);
    record.set("along_feature_variation_max", along_->column_spread_max);
  }
  return record;
}

}  // namespace fishbone::stdlib
