#include "stdlib/stitch_steps.h"

#include <bit>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string_view>

#include "geom/method/face_locator.h"
#include "geom/method/patch.h"

namespace fishbone::stdlib {

namespace {

// A step's result as a value of the memo. Never seen by scripts.
template <typename T>
class StepObject : public lang::Object {
 public:
  StepObject(std::string_view name, T value) : name_(name), value_(std::move(value)) {}
  std::string_view type_name() const override { return name_; }
  const T& value() const { return value_; }

 private:
  std::string_view name_;
  T value_;
};

// The step's value from the memo, or computed there; without a key, computed.
template <typename T>
std::shared_ptr<const StepObject<T>> step(lang::CallContext& context, std::string_view name,
                                          const std::optional<lang::Fingerprint>& key,
                                          const std::function<T()>& compute) {
  const auto make = [&] {
    return lang::Value::object(std::make_shared<const StepObject<T>>(name, compute()));
  };
  if (key) {
    if (auto kept = context.memoized(*key, make).template as<StepObject<T>>()) return kept;
  }
  return make().template as<StepObject<T>>();  // no key (or, never seen, a key of another step)
}

lang::Hasher& add_bits(lang::Hasher& hasher, double value) {
  return hasher.add(std::bit_cast<std::uint64_t>(value));
}

lang::Hasher& add_bits(lang::Hasher& hasher, const geom::Vec3& p) {
  return add_bits(add_bits(add_bits(hasher, p[0]), p[1]), p[2]);
}

lang::Hasher& add_point(lang::Hasher& hasher, const geom::CutPoint& point) {
  const geom::SurfacePoint& where = point.where;
  hasher.add(point.piece).add(static_cast<std::uint64_t>(where.kind));
  hasher.add(static_cast<std::uint64_t>(where.vertex.idx()))
      .add(static_cast<std::uint64_t>(where.edge.idx()))
      .add(static_cast<std::uint64_t>(where.face.idx()));
  add_bits(hasher, where.t);
  add_bits(hasher, where.barycentric);
  return add_bits(hasher, point.position);
}

struct Steps {
  geom::StitchOptions options;
  std::optional<lang::Fingerprint> target;  // the target value's fingerprint
  geom::StitchBoundary boundary;
  std::optional<lang::Fingerprint> cut_key;
  std::shared_ptr<const StepObject<geom::RegionCut>> cut;
};

// Steps 1 and 2 (and the face locator a grid from another mesh needs, a step of its own).
Steps boundary_and_cut(lang::CallContext& context, const lang::Value& target_value,
                       const MeshObject& target, const GridObject& grid) {
  Steps steps;
  steps.target = context.fingerprint(target_value);
  steps.options.target_identity = target.identity();
  std::shared_ptr<const StepObject<geom::FaceLocator>> locator;
  if (grid.grid().source != target.identity()) {
    std::optional<lang::Fingerprint> key;
    if (steps.target) key = lang::Hasher().add("face locator").add(*steps.target).finish();
    locator = step<geom::FaceLocator>(context, "face locator", key,
                                      [&] { return geom::FaceLocator(target.mesh()); });
    steps.options.locator = &locator->value();
  }
  steps.boundary = geom::stitch_boundary(target.mesh(), grid.grid(), steps.options);
  steps.options.locator = nullptr;  // not kept: the steps below do not use it
  if (steps.target) steps.cut_key = cut_key(*steps.target, steps.boundary, steps.options.snap);
  steps.cut = step<geom::RegionCut>(context, "stitch cut", steps.cut_key, [&] {
    return geom::cut_boundary(target.mesh(), grid.grid(), steps.boundary, steps.options);
  });
  return steps;
}

}  // namespace

lang::Fingerprint cut_key(const lang::Fingerprint& target, const geom::StitchBoundary& boundary,
                          double snap) {
  lang::Hasher hasher;
  hasher.add("stitch cut").add(target);
  add_bits(hasher, snap);
  hasher.add(boundary.loops.size());
  for (const auto& loop : boundary.loops) {
    hasher.add(loop.size());
    for (const geom::CutPoint& point : loop) add_point(hasher, point);
  }
  return hasher.finish();
}

lang::Fingerprint seam_key(const lang::Fingerprint& cut, const geom::Grid& grid,
                           const geom::StitchBoundary& boundary,
                           const geom::StitchOptions& options) {
  lang::Hasher hasher;
  hasher.add("stitch seam").add(cut).add(static_cast<std::uint64_t>(options.fan_crossings));
  hasher.add(grid.rib_count).add(grid.sample_count);
  hasher.add(static_cast<std::uint64_t>(grid.ring)).add(static_cast<std::uint64_t>(grid.loop));
  hasher.add(boundary.step_start.size());
  for (const auto& starts : boundary.step_start) {
    hasher.add(starts.size());
    for (const std::size_t k : starts) hasher.add(k);
  }
  const std::vector<geom::PatchTriangle> patch = geom::patch_triangles(grid, options.patch);
  hasher.add(patch.size());
  for (const geom::PatchTriangle& t : patch)
    for (const std::size_t k : t) hasher.add(k);
  return hasher.finish();
}

lang::Fingerprint layout_key(const lang::Fingerprint& target, const geom::FaceReplacement& edit) {
  lang::Hasher hasher;
  hasher.add("stitch layout").add(target).add(edit.removed.size());
  for (const geom::FaceHandle f : edit.removed) hasher.add(static_cast<std::uint64_t>(f.idx()));
  hasher.add(edit.new_points.size()).add(edit.new_triangles.size());
  for (const geom::Triangle& t : edit.new_triangles)
    for (const int v : t) hasher.add(static_cast<std::uint64_t>(static_cast<std::uint32_t>(v)));
  return hasher.finish();
}

geom::StitchPlan plan_stitch(lang::CallContext& context, const lang::Value& target_value,
                             const MeshObject& target, const GridObject& grid) {
  const Steps steps = boundary_and_cut(context, target_value, target, grid);
  std::optional<lang::Fingerprint> seam;
  if (steps.cut_key) seam = seam_key(*steps.cut_key, grid.grid(), steps.boundary, steps.options);
  const auto mended = step<geom::MendedSeam>(context, "stitch seam", seam, [&] {
    return geom::mend_seam(target.mesh(), grid.grid(), steps.boundary, steps.cut->value(),
                           steps.options);
  });
  geom::StitchPlan plan = geom::plan_stitch(target.mesh(), grid.grid(), steps.boundary,
                                            steps.cut->value(), mended->value(), steps.options);
  std::optional<lang::Fingerprint> key;
  if (steps.target) key = layout_key(*steps.target, plan.edit);
  plan.layout = step<geom::ReplacedMesh>(context, "stitch layout", key, [&] {
                  return geom::stitch_layout(target.mesh(), plan);
                })->value();
  return plan;
}

std::vector<geom::FaceHandle> stitch_region(lang::CallContext& context,
                                            const lang::Value& target_value,
                                            const MeshObject& target, const GridObject& grid) {
  return boundary_and_cut(context, target_value, target, grid).cut->value().removed_faces;
}

}  // namespace fishbone::stdlib
