// Builtins of the resampling method (paper, section 4): backbone, cut, snap, trajectory and its
// criteria, resample, smooth, stitch. Each is a pure function of its arguments: the
// interpreter caches them.
#include <fmt/format.h>

#include "geom/mesh/errors.h"
#include "geom/method/backbone.h"
#include "geom/method/grid.h"
#include "geom/method/ribs.h"
#include "geom/method/smooth.h"
#include "geom/method/snap.h"
#include "geom/method/trajectory.h"
#include "geom/method/untangle.h"
#include "geom/profile/reshape.h"
#include "geom/stitch/stitch.h"
#include "stdlib/builtin_support.h"
#include "stdlib/stdlib.h"
#include "stdlib/stitch_steps.h"

namespace fishbone::stdlib {

using lang::Arguments;
using lang::Builtin;
using lang::CallContext;
using lang::Type;
using lang::Value;

namespace {

const Type pick_type = Type::object("pick");

// A point of the mesh picked by element: vertex(12), face_point(40, (0.2, 0.3, 0.5)).
class PickObject : public lang::Object {
 public:
  PickObject(geom::SurfacePoint point, std::string text) : point_(point), text_(std::move(text)) {}
  std::string_view type_name() const override { return "pick"; }
  std::string describe() const override { return text_; }
  const geom::SurfacePoint& point() const { return point_; }

 private:
  geom::SurfacePoint point_;
  std::string text_;
};

std::vector<geom::Pick> picks(const Arguments& args, std::string_view name) {
  std::vector<geom::Pick> result;
  const lang::List& list = args.list(name);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Value& item = list[i];
    if (item.is_vector() && item.as_vector().size() == 3) {
      result.emplace_back(to_vec3(item.as_vector()));
    } else if (auto pick = item.as<PickObject>()) {
      result.emplace_back(pick->point());
    } else {
      args.fail(name, fmt::format("{}[{}] must be a point (x, y, z) or a pick such as vertex(12), "
                                  "not {}",
                                  name, i, lang::with_article(lang::type_name(item))));
    }
  }
  return result;
}

void add_picks(lang::BuiltinModule& module) {
  module.add(Builtin{"vertex",
                     {lang::required_param("id", Type::number(), "vertex index, from 0")},
                     pick_type,
                     [](CallContext&, const Arguments& args) {
                       const std::int64_t id = args.integer("id");
                       if (id < 0) args.fail("id", "a vertex index is >= 0");
                       return Value::object(std::make_shared<const PickObject>(
                           geom::SurfacePoint::at_vertex(geom::VertexHandle(static_cast<int>(id))),
                           fmt::format("vertex({})", id)));
                     },
                     "a backbone point at a vertex of the mesh"});
  module.add(Builtin{
      "face_point",
      {lang::required_param("id", Type::number(), "face index, from 0"),
       lang::required_param("barycentric", Type::vector(3), "weights of the face's corners")},
      pick_type,
      [](CallContext&, const Arguments& args) {
        const std::int64_t id = args.integer("id");
        if (id < 0) args.fail("id", "a face index is >= 0");
        const geom::Vec3 weights = to_vec3(args.vector("barycentric"));
        return Value::object(std::make_shared<const PickObject>(
            geom::SurfacePoint::in_face(geom::FaceHandle(static_cast<int>(id)), weights),
            fmt::format("face_point({}, ({}, {}, {}))", id, weights[0], weights[1], weights[2])));
      },
      "a backbone point inside a face of the mesh, by barycentric coordinates"});
}

void add_backbone(lang::BuiltinModule& module) {
  module.add(Builtin{
      "backbone",
      {lang::required_param("mesh", mesh_type),
       lang::required_param("through", Type::list(), "points (x, y, z) or picks"),
       lang::default_param("fit", Type::string(), "interpolate",
                           "\"interpolate\" | \"approximate\""),
       lang::default_param("smoothing", Type::number(), 0.0,
                           "approximate: weight of the bending penalty"),
       lang::default_param("closed", Type::boolean(), false,
                           "a loop (a rim): the last point joins the first; at least 3 points")},
      backbone_type,
      [](CallContext&, const Arguments& args) {
        const auto mesh = args.object<MeshObject>("mesh");
        geom::BackboneOptions options;
        const std::string& fit = args.string("fit");
        if (fit == "interpolate")
          options.fit = geom::BackboneFit::interpolate;
        else if (fit == "approximate")
          options.fit = geom::BackboneFit::approximate;
        else
          args.fail("fit", "fit must be \"interpolate\" or \"approximate\", not \"" + fit + "\"");
        options.smoothing = args.number("smoothing");
        const auto through = picks(args, "through");
        options.closed = args.boolean("closed");  // the core checks the picks of a loop
        auto points = geom::resolve_picks(mesh->mesh(), through);
        return Value::object(
            std::make_shared<const BackboneObject>(geom::make_backbone(points, options)));
      },
      "a smooth curve along a feature through (or near) picked points; closed: a loop"});
}

geom::StationSpec station_spec(const Arguments& args, double length,
                               const lang::ResourceLimits& limits) {
  const std::string_view mode = args.exactly_one_of({"count", "step", "adaptive"});
  if (mode == "count") {
    check_limit(args, "count", args.number("count"), "ribs", "ribs", limits);
    return geom::StationSpec::by_count(count_argument(args, "count"));
  }
  if (mode == "step") {
    const double step = args.number("step");
    // (the core checks that the step is > 0; an impossible count of ribs is refused first)
    if (step > 0) check_limit(args, "step", std::floor(length / step) + 1, "ribs", "ribs", limits);
    return geom::StationSpec::by_step(step);
  }
  return geom::StationSpec::adaptive(args.number("adaptive"));
}

void add_cut(lang::BuiltinModule& module) {
  module.add(Builtin{
      "cut",
      {lang::required_param("mesh", mesh_type), lang::required_param("backbone", backbone_type),
       lang::optional_param(
           "count", Type::number(),
           "number of ribs, both ends included (a closed backbone: all round, >= 3)"),
       lang::optional_param("step", Type::number(), "arc length between ribs"),
       lang::optional_param("adaptive", Type::number(),
                            "degrees the backbone may turn between ribs"),
       lang::required_param("reach", Type::number(), "how far each rib extends (arc length)"),
       lang::optional_param("start_normal", Type::vector(3),
                            "a corner at the start: the first rib's plane normal (a mitre plane, "
                            "docs/corners.md); the ribs within fan of it turn towards it"),
       lang::optional_param("end_normal", Type::vector(3),
                            "a corner at the end: the last rib's plane normal"),
       lang::default_param("fan", Type::number(), 0.0,
                           "arc length over which the ribs turn to an end's plane (0: the reach)")},
      ribs_type,
      [](CallContext& context, const Arguments& args) {
        const auto mesh = args.object<MeshObject>("mesh");
        const auto backbone = args.object<BackboneObject>("backbone");
        geom::CutOptions options;
        options.stations = station_spec(args, backbone->backbone().length(), context.limits());
        options.reach = args.number("reach");
        if (args.has("start_normal")) options.start_normal = to_vec3(args.vector("start_normal"));
        if (args.has("end_normal")) options.end_normal = to_vec3(args.vector("end_normal"));
        options.fan = args.number("fan");
        return Value::object(std::make_shared<const RibsObject>(
            mesh, geom::cut(mesh->mesh(), backbone->backbone(), options), options.stations));
      },
      "ribs: the mesh cut by planes orthogonal to the backbone at its stations"});
}

using lang::Record;

Value indices(const std::vector<std::size_t>& values) {
  lang::List list;
  for (std::size_t v : values) list.push_back(Value(static_cast<double>(v)));
  return Value::list(std::move(list));
}

// What snap did, as the snapped backbone's field `snap`: its rounds, every round's movement
// (mesh units; the last is under the tolerance when it converged), the last round's outliers
// and the stations that still moved more than the tolerance.
Record snap_record(const geom::SnapResult& result) {
  std::vector<std::size_t> moving;
  for (const auto& [station, distance] : result.disagreeing) moving.push_back(station);
  return Record{
      {"rounds", static_cast<double>(result.iterations)},
      {"movement", Value::list(lang::List(result.movements.begin(), result.movements.end()))},
      {"converged", result.converged},
      {"outliers", indices(result.outliers)},
      {"still_moving", indices(moving)}};
}

// "3-7, 12": the first ribs of overlapping pairs, in ranges.
std::string overlap_ranges(const std::vector<geom::RibOverlap>& overlaps) {
  std::string text;
  for (std::size_t k = 0; k < overlaps.size();) {
    std::size_t end = k;
    while (end + 1 < overlaps.size() && overlaps[end + 1].first == overlaps[end].first + 1) ++end;
    if (!text.empty()) text += ", ";
    text += end == k ? fmt::format("{} and {}", overlaps[k].first, overlaps[k].first + 1)
                     : fmt::format("{}-{}", overlaps[k].first, overlaps[end].first + 1);
    k = end + 1;
  }
  return text;
}

// What untangle did, as the ribs' field `untangle`: the overlapping pairs it found (each by its
// first rib) and those left, the deepest overlap before and after, the filter passes.
Record untangle_record(const geom::UntangleResult& result) {
  const auto firsts = [](const std::vector<geom::RibOverlap>& overlaps) {
    std::vector<std::size_t> list;
    for (const auto& overlap : overlaps) list.push_back(overlap.first);
    return list;
  };
  const auto deepest = [](const std::vector<geom::RibOverlap>& overlaps) {
    double depth = 0;
    for (const auto& overlap : overlaps) depth = std::max(depth, overlap.depth);
    return depth;
  };
  return Record{{"found", static_cast<double>(result.before.size())},
                {"left", static_cast<double>(result.remaining.size())},
                {"overlapping", indices(firsts(result.before))},
                {"still_overlapping", indices(firsts(result.remaining))},
                {"depth_before", deepest(result.before)},
                {"depth_after", deepest(result.remaining)},
                {"filter_passes", static_cast<double>(result.filter_passes)}};
}

void add_snap(lang::BuiltinModule& module) {
  module.add(Builtin{
      "snap",
      {lang::required_param("backbone", backbone_type), lang::required_param("ribs", ribs_type),
       lang::default_param("iterations", Type::number(), 10, "at most this many rounds"),
       lang::default_param("tolerance", Type::number(), 1e-3,
                           "stop when the backbone moves less than this x reach")},
      backbone_type,
      [](CallContext& context, const Arguments& args) {
        const auto backbone = args.object<BackboneObject>("backbone");
        const auto ribs = args.object<RibsObject>("ribs");
        geom::SnapOptions options;
        options.stations = ribs->spec();
        check_limit(args, "iterations", args.number("iterations"), "iterations", "iterations",
                    context.limits());
        options.max_iterations = count_argument(args, "iterations");
        options.tolerance = args.number("tolerance");
        geom::SnapResult result =
            geom::snap(ribs->mesh()->mesh(), backbone->backbone(), ribs->ribs(), options);
        if (result.converged)
          context.remark(geom::snap_remark(result));
        else
          context.warn(geom::snap_warning(result));
        return Value::object(std::make_shared<const BackboneObject>(std::move(result.backbone),
                                                                    snap_record(result)));
      },
      "the backbone moved onto the crest line of its ribs (cut again to get its ribs)"});
}

void add_untangle(lang::BuiltinModule& module) {
  module.add(Builtin{
      "untangle",
      {lang::required_param("ribs", ribs_type),
       lang::required_param("width", Type::number(),
                            "distance of the two side trajectories from the centre"),
       lang::optional_param("centre", trajectory_type, "default: the backbone (u = 0)"),
       lang::default_param("filter", Type::number(), 0.0,
                           "low-pass strength along the feature (0: the width)")},
      ribs_type,
      [](CallContext& context, const Arguments& args) {
        const auto ribs = args.object<RibsObject>("ribs");
        geom::UntangleOptions options;
        options.width = args.number("width");
        options.filter = args.number("filter");
        if (args.has("centre")) options.centre = trajectory_on(args, "centre", *ribs)->trajectory();
        geom::UntangleResult result = geom::untangle(ribs->mesh()->mesh(), ribs->ribs(), options);
        if (!result.remaining.empty())
          context.warn(fmt::format(
              "untangle found {} overlapping pairs of ribs (ribs {}) and removed {}; {} still "
              "overlap after {} filter passes (the first: ribs {} and {}); a larger filter or a "
              "smaller width may help",
              result.before.size(), overlap_ranges(result.before),
              result.before.size() > result.remaining.size()
                  ? result.before.size() - result.remaining.size()
                  : 0,
              result.remaining.size(), result.filter_passes, result.remaining.front().first,
              result.remaining.front().first + 1));
        else if (!result.before.empty())
          context.remark(fmt::format(
              "untangle found {} overlapping pairs of ribs (ribs {}) and removed them in {} "
              "filter passes",
              result.before.size(), overlap_ranges(result.before), result.filter_passes));
        else
          context.remark(
              "untangle found no overlapping ribs (each rib re-cut through its "
              "filtered side points)");
        Record record = untangle_record(result);
        return Value::object(std::make_shared<const RibsObject>(
            ribs->mesh(), std::move(result.ribs), ribs->spec(), std::move(record)));
      },
      "ribs re-cut with tilted planes where they overlap (paper, Figure 6)"});
}

Value criterion(geom::Criterion criterion, std::string text) {
  return Value::object(
      std::make_shared<const CriterionObject>(std::move(criterion), std::move(text)));
}

void add_criteria(lang::BuiltinModule& module) {
  module.add(
      Builtin{"offset",
              {lang::required_param("distance", Type::number(), "signed arc length along the ribs"),
               lang::optional_param("from", trajectory_type, "default: the backbone (u = 0)")},
              criterion_type,
              [](CallContext&, const Arguments& args) {
                geom::Offset offset;
                offset.distance = args.number("distance");
                std::string text = fmt::format("offset({})", lang::format_number(offset.distance));
                if (args.has("from")) {
                  offset.from = args.object<TrajectoryObject>("from")->trajectory();
                  text = fmt::format("offset({}, from = {})", lang::format_number(offset.distance),
                                     offset.from->criterion);
                }
                return criterion(std::move(offset), std::move(text));
              },
              "criterion: a constant distance along the ribs from a trajectory or the backbone"});
  module.add(Builtin{"crest",
                     {lang::default_param("window", Type::number(), 0.0,
                                          "half-width of the search window (0: half the reach)")},
                     criterion_type,
                     [](CallContext&, const Arguments& args) {
                       geom::Crest crest;
                       crest.window = args.number("window");
                       geom::check_criterion(crest);
                       return criterion(crest, "crest()");
                     },
                     "criterion: the middle of the bend on each rib"});
  module.add(Builtin{"orthogonal",
                     {lang::required_param("seed", Type::vector(3), "a point near the ribs")},
                     criterion_type,
                     [](CallContext&, const Arguments& args) {
                       geom::Orthogonal orthogonal;
                       orthogonal.seed = to_vec3(args.vector("seed"));
                       return criterion(orthogonal, "orthogonal");
                     },
                     "criterion: step from rib to rib orthogonally to the ribs"});
  module.add(
      Builtin{"through",
              {lang::required_param("points", Type::list_of(Type::vector(3)), "at least 2 points")},
              criterion_type,
              [](CallContext&, const Arguments& args) {
                geom::Through through;
                for (const auto& point : args.list("points"))
                  through.points.push_back(to_vec3(point.as_vector()));
                geom::check_criterion(through);
                const std::string text = fmt::format("through({} points)", through.points.size());
                return criterion(std::move(through), text);
              },
              "criterion: a smooth curve through the points, met with each rib"});
  module.add(Builtin{
      "trajectory",
      {lang::required_param("ribs", ribs_type), lang::required_param("criterion", criterion_type)},
      trajectory_type,
      [](CallContext& context, const Arguments& args) {
        const auto ribs = args.object<RibsObject>("ribs");
        const auto criterion = args.object<CriterionObject>("criterion");
        geom::Trajectory trajectory =
            geom::trajectory(ribs->mesh()->mesh(), ribs->ribs(), criterion->criterion());
        if (!trajectory.clamped.empty()) context.warn(geom::clamped_message(trajectory));
        return Value::object(std::make_shared<const TrajectoryObject>(ribs, std::move(trajectory)));
      },
      "a trajectory: one rib coordinate per rib, marched by the criterion"});
}

void add_resample(lang::BuiltinModule& module) {
  module.add(Builtin{
      "resample",
      {lang::required_param("ribs", ribs_type), lang::required_param("a", trajectory_type),
       lang::optional_param("b", trajectory_type, "absent: the whole closed ribs, starting at a"),
       lang::required_param("samples", Type::number(), "samples on every rib, both ends included"),
       lang::default_param("surface", Type::string(), "faces",
                           "\"faces\": on the input's faces; \"smooth\": on a local smooth fit")},
      grid_type,
      [](CallContext& context, const Arguments& args) {
        const auto ribs = args.object<RibsObject>("ribs");
        const auto a = trajectory_on(args, "a", *ribs);
        check_limit(args, "samples", args.number("samples"), "samples", "samples",
                    context.limits());
        check_limit(args, "samples",
                    args.number("samples") * static_cast<double>(ribs->ribs().ribs.size()),
                    fmt::format("grid points ({} ribs of {} samples)", ribs->ribs().ribs.size(),
                                lang::format_number(args.number("samples"))),
                    "grid_points", context.limits());
        geom::GridOptions options;
        options.samples = count_argument(args, "samples");
        options.surface = geom::parse_grid_surface(args.string("surface"));
        const geom::Mesh& mesh = ribs->mesh()->mesh();
        geom::Grid grid =
            args.has("b")
                ? geom::make_grid(mesh, ribs->ribs(), a->trajectory().u,
                                  trajectory_on(args, "b", *ribs)->trajectory().u, options)
                : geom::make_ring_grid(mesh, ribs->ribs(), a->trajectory().u, options);
        if (const std::string warning = geom::fit_fallback_warning(grid.fit, grid.samples.size());
            !warning.empty())
          context.warn(warning);
        return Value::object(
            std::make_shared<const GridObject>(ribs, std::move(grid), GridOrigin::resample));
      },
      "the grid: equal arc-length samples on every rib between two trajectories"});
  module.add(
      Builtin{"smooth",
              {lang::required_param("grid", grid_type),
               lang::default_param("iterations", Type::number(), 1),
               lang::default_param("weight", Type::number(), 0.5, "in (0, 1]")},
              grid_type,
              [](CallContext& context, const Arguments& args) {
                const auto grid = args.object<GridObject>("grid");
                check_limit(args, "iterations", args.number("iterations"), "iterations",
                            "iterations", context.limits());
                if (grid->origin() == GridOrigin::reshape)
                  args.fail("grid",
                            "smooth keeps samples on the mesh's ribs, which would undo a reshape: "
                            "smooth the grid before reshaping it");
                geom::SmoothOptions options;
                options.iterations = count_argument(args, "iterations");
                options.weight = args.number("weight");
                const auto& ribs = grid->ribs();
                return Value::object(std::make_shared<const GridObject>(
                    ribs, geom::smooth(ribs->mesh()->mesh(), ribs->ribs(), grid->grid(), options),
                    GridOrigin::smooth));
              },
              "the grid smoothed along its trajectories; every sample stays on its rib"});
}

void add_stitch(lang::BuiltinModule& module) {
  module.add(Builtin{
      "stitch",
      {lang::required_param("mesh", mesh_type), lang::required_param("grid", grid_type),
       lang::default_param("edited_only", Type::boolean(), false,
                           "a reshaped grid: stitch only its columns from trajectory a to b (the "
                           "mesh keeps its own faces outside them)")},
      mesh_type,
      [](CallContext& context, const Arguments& args) {
        const auto target = args.object<MeshObject>("mesh");
        auto grid = args.object<GridObject>("grid");
        if (args.boolean("edited_only")) {
          if (grid->origin() != GridOrigin::reshape)
            args.fail("edited_only",
                      fmt::format("edited_only = true stitches the columns a reshape edited, but "
                                  "this grid comes from {}: reshape it first, or leave "
                                  "edited_only out",
                                  origin_name(grid->origin())));
          grid = std::make_shared<const GridObject>(grid->ribs(), geom::edited_part(grid->grid()),
                                                    grid->origin(), grid->profile());
        }
        const geom::Grid& g = grid->grid();
        for (std::size_t j = 0; j < g.sample_count && !g.loop; ++j)  // a loop grid has no ends
          if (!geom::is_on_source(g.at(0, j)) || !geom::is_on_source(g.at(g.rib_count - 1, j)))
            args.fail("grid",
                      "the end ribs of this grid were edited by reshape (taper = 0), so "
                      "they no longer lie on the mesh; stitch needs them there: reshape "
                      "with taper >= 1");
        // Planned now (every complaint is made here), built when the whole mesh is needed;
        // the cut and the layout are steps in the call memo (stdlib/stitch_steps.h).
        auto plan = std::make_shared<const geom::StitchPlan>(
            plan_stitch(context, args.get("mesh"), *target, *grid));
        return Value::object(std::make_shared<const MeshObject>(target, std::move(plan), grid));
      },
      "the mesh with the grid's patch stitched in, watertight"});
}

}  // namespace

lang::BuiltinModule method_module() {
  lang::BuiltinModule module("method");
  add_picks(module);
  add_backbone(module);
  add_cut(module);
  add_snap(module);
  add_untangle(module);
  add_criteria(module);
  add_resample(module);
  add_stitch(module);
  return module;
}

std::unique_ptr<lang::BuiltinTable> make_builtins() {
  auto table = std::make_unique<lang::BuiltinTable>();
  table->add_module(lang::core_module());
  table->add_module(with_argument_errors(mesh_module()));
  table->add_module(with_argument_errors(method_module()));
  table->add_module(with_argument_errors(profile_module()));
  table->add_module(with_argument_errors(feature_module()));
  table->add_module(with_argument_errors(picture_module()));
  return table;
}

}  // namespace fishbone::stdlib
