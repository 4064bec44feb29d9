#pragma once
// The geometric values of the language: lang::Object wrappers around the geometry core's
// results. Each holds its result behind a shared_ptr to const (values are immutable and shared
// by the cache) and keeps alive what its handles refer to (ribs keep their mesh, grids their
// ribs), so no value can dangle.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geom/mesh/mesh.h"
#include "geom/mesh/reference.h"
#include "geom/method/backbone.h"
#include "geom/method/grid.h"
#include "geom/method/grid_metrics.h"
#include "geom/method/ribs.h"
#include "geom/method/sample_normals.h"
#include "geom/method/trajectory.h"
#include "geom/metrics/metrics.h"
#include "geom/stitch/stitch.h"
#include "lang/value.h"

namespace fishbone::stdlib {

class GridObject;

// A face set of a mesh that a grid's patch occupies: the patch faces of a stitched mesh. The
// region keeps its grid alive, so the grid's identity cannot be reused while the mesh lives.
struct Region {
  std::shared_ptr<const GridObject> grid;
  std::vector<geom::FaceHandle> faces;
};

// A mesh value. Most hold their mesh. A stitched mesh holds its target and the stitch's plan
// (geom/stitch/stitch.h) and builds its mesh only when something first needs the whole of it (a
// save, a render, a cut or another stitch into it): the patch's figures are read from the plan
// (patch_neighbourhood), so a design variant that changes only the patch costs O(patch) rather
// than a copy of the target (a million faces: ~150 ms). Once built it lets go of the target and
// the plan (a chain of stitches holds one mesh at a time). Building is deterministic and changes
// no figure and no byte, whenever it happens. What is reused between values (the cut of an
// unchanged boundary, a face locator) lives in the interpreter's call memo (stdlib/stitch_steps.h),
// not here; what a value computes of itself on demand (its mesh, its identity) is kept in it.
// The interpreter runs no threads: nothing here is locked.
//
// A replay (a radius change) stitches a new patch into the same target with the same cut and
// layout: only the patch's new points move. So a built stitched mesh is recycled: when the value
// that built it dies while nothing else holds its mesh (the last reference, so no binding, REPL
// history or other value can see it change), it is handed to its target as a spare; the next
// stitched value built from that target with an edit of the same shape (the same removed faces,
// number of new points and triangles, hence the same layout) takes the spare and sets its new
// points' positions, instead of copying the target again (~100 ms for a million faces). The
// result is element for element the mesh build_stitch makes. A target keeps at most one spare.
class MeshObject : public lang::Object {
 public:
  MeshObject(std::shared_ptr<const geom::Mesh> mesh, geom::ReferencePtr reference,
             std::string origin, std::vector<Region> regions = {});
  // `target` with the patch of `grid` stitched in, as `plan` (made on target->mesh()) says.
  MeshObject(std::shared_ptr<const MeshObject> target, std::shared_ptr<const geom::StitchPlan> plan,
             std::shared_ptr<const GridObject> grid);
  ~MeshObject() override;
  MeshObject(const MeshObject&) = delete;
  MeshObject& operator=(const MeshObject&) = delete;
  std::string_view type_name() const override { return "mesh"; }
  std::string describe() const override;
  std::optional<lang::Record> to_record() const override;

  // The whole mesh; a stitched mesh is built on the first call (once).
  const geom::Mesh& mesh() const;
  // Whether mesh() has the mesh at hand (always, but for a stitched mesh not yet needed).
  bool built() const { return mesh_ != nullptr; }
  std::size_t vertex_count() const;  // without building
  std::size_t face_count() const;
  // identify(mesh()) (geom/method/grid.h), computed on the first call: it hashes every vertex
  // and face.
  const geom::MeshIdentity& identity() const;
  // The exact surface of a generated shape; null for a loaded or edited mesh.
  const geom::ReferencePtr& reference() const { return reference_; }
  const std::string& origin() const { return origin_; }
  // The faces a stitched grid occupies in this mesh, if it was stitched here.
  const Region* region_of(const GridObject& grid) const;
  // The same faces with the faces around them (geom/metrics/metrics.h), without building the mesh
  // (read from the stitch's plan until it is built); nullopt unless `grid` was stitched here.
  std::optional<geom::FaceNeighbourhood> patch_neighbourhood(const GridObject& grid) const;
  // Whether this mesh's last build reused a dead variant's mesh (see above), and whether this
  // target holds a spare now: for the tests and the benchmarks.
  bool recycled() const { return recycled_; }
  bool has_spare() const { return spare_ != nullptr; }

 private:
  // A stitched mesh not built yet.
  struct Pending {
    std::shared_ptr<const MeshObject> target;
    std::shared_ptr<const geom::StitchPlan> plan;
  };
  // A stitched mesh once built: where it came from, to hand its mesh back when this value dies.
  // The target is held weakly (a chain of stitches still holds one mesh at a time).
  struct Origin {
    std::weak_ptr<const MeshObject> target;
    std::shared_ptr<const geom::StitchPlan> plan;
  };
  // A mesh a dead stitched value built from this one by `plan`, which nothing else references.
  struct Spare {
    std::shared_ptr<geom::Mesh> mesh;
    std::shared_ptr<const geom::StitchPlan> plan;
  };
  // The spare, when it was built by an edit of the same shape as `plan` (then it is taken);
  // null otherwise (and a spare that does not fit is dropped).
  std::shared_ptr<geom::Mesh> take_spare(const geom::StitchPlan& plan) const;

  mutable std::shared_ptr<const geom::Mesh> mesh_;  // set once: at construction or when built
  mutable std::shared_ptr<const Pending> pending_;  // until built
  mutable std::optional<Origin> built_from_;        // a stitched mesh, once built
  mutable std::unique_ptr<Spare> spare_;            // see take_spare
  mutable bool recycled_ = false;
  mutable std::optional<geom::MeshIdentity> identity_;
  geom::ReferencePtr reference_;
  std::string origin_;  // "blend_box", "load(\"part.off\")", "stitch"
  std::vector<Region> regions_;
};

class BackboneObject : public lang::Object {
 public:
  // `snapped`: what snap did to make it (its record's field `snap`), for a snapped backbone.
  explicit BackboneObject(geom::Backbone backbone,
                          std::optional<lang::Record> snapped = std::nullopt)
      : backbone_(std::move(backbone)), snapped_(std::move(snapped)) {}
  std::string_view type_name() const override { return "backbone"; }
  std::string describe() const override;
  std::optional<lang::Record> to_record() const override;
  const geom::Backbone& backbone() const { return backbone_; }

 private:
  geom::Backbone backbone_;
  std::optional<lang::Record> snapped_;
};

class RibsObject : public lang::Object {
 public:
  // `untangled`: what untangle did to make them (their record's field `untangle`).
  RibsObject(std::shared_ptr<const MeshObject> mesh, geom::Ribs ribs, geom::StationSpec spec,
             std::optional<lang::Record> untangled = std::nullopt)
      : mesh_(std::move(mesh)),
        ribs_(std::move(ribs)),
        spec_(spec),
        untangled_(std::move(untangled)) {}
  std::string_view type_name() const override { return "ribs"; }
  std::string describe() const override;
  std::optional<lang::Record> to_record() const override;
  const std::shared_ptr<const MeshObject>& mesh() const { return mesh_; }
  const geom::Ribs& ribs() const { return ribs_; }
  const geom::StationSpec& spec() const { return spec_; }

 private:
  std::shared_ptr<const MeshObject> mesh_;
  geom::Ribs ribs_;
  geom::StationSpec spec_;
  std::optional<lang::Record> untangled_;
};

// A trajectory criterion not yet applied to ribs: `crest()`, `offset(0.5, from = crest)`.
class CriterionObject : public lang::Object {
 public:
  explicit CriterionObject(geom::Criterion criterion, std::string text)
      : criterion_(std::move(criterion)), text_(std::move(text)) {}
  std::string_view type_name() const override { return "criterion"; }
  std::string describe() const override { return text_; }
  const geom::Criterion& criterion() const { return criterion_; }

 private:
  geom::Criterion criterion_;
  std::string text_;
};

class TrajectoryObject : public lang::Object {
 public:
  TrajectoryObject(std::shared_ptr<const RibsObject> ribs, geom::Trajectory trajectory)
      : ribs_(std::move(ribs)), trajectory_(std::move(trajectory)) {}
  std::string_view type_name() const override { return "trajectory"; }
  std::string describe() const override;
  std::optional<lang::Record> to_record() const override;
  const std::shared_ptr<const RibsObject>& ribs() const { return ribs_; }
  const geom::Trajectory& trajectory() const { return trajectory_; }

 private:
  std::shared_ptr<const RibsObject> ribs_;
  geom::Trajectory trajectory_;
};

// What reshape solved, over the ribs that follow the profile fully (weight 1: the tapered end
// ribs blend it with the source): per profile element its grid columns and the range of its
// solved radius, length and turn over those ribs. A reshaped grid's record shows it as
// `profile`, so a script can report (and a test check) the radius it got.
struct ProfileSummary {
  struct Element {
    std::string kind;  // "line" | "arc"
    std::size_t first_column = 0, last_column = 0;
    double radius_min = 0, radius_max = 0;  // arcs
    double length_min = 0, length_max = 0;
    double turn_min = 0, turn_max = 0;  // arcs, degrees, signed
  };
  std::string name;
  std::size_t ribs = 0;  // ribs summarised (weight 1; 0 when the taper covers every rib,
                         // and then the ranges are 0)
  std::vector<Element> elements;
};

// The builtin that made a grid (its provenance: "origin" in the grid's record).
enum class GridOrigin { resample, smooth, reshape };
std::string_view origin_name(GridOrigin origin);

class GridObject : public lang::Object {
 public:
  GridObject(std::shared_ptr<const RibsObject> ribs, geom::Grid grid, GridOrigin origin,
             std::optional<ProfileSummary> profile = std::nullopt)
      : ribs_(std::move(ribs)),
        grid_(std::move(grid)),
        origin_(origin),
        profile_(std::move(profile)) {}
  std::string_view type_name() const override { return "grid"; }
  std::string describe() const override;
  std::optional<lang::Record> to_record() const override;
  const std::shared_ptr<const RibsObject>& ribs() const { return ribs_; }
  const geom::Grid& grid() const { return grid_; }
  GridOrigin origin() const { return origin_; }
  const std::optional<ProfileSummary>& profile() const { return profile_; }

 private:
  std::shared_ptr<const RibsObject> ribs_;
  geom::Grid grid_;
  GridOrigin origin_;
  std::optional<ProfileSummary> profile_;  // reshaped grids
};

// Figures measured by `noise(...)`: a record with the metrics' JSON names.
class MetricsObject : public lang::Object {
 public:
  // `along`: the along-feature variation, when the region is a grid's patch.
  // `spread`: the normals' spread at the grid's points, when the region is a grid's.
  MetricsObject(geom::MeshMetrics metrics, std::string region,
                std::optional<geom::AlongFeatureVariation> along = std::nullopt,
                std::optional<geom::SampleNormalSpread> spread = std::nullopt)
      : metrics_(std::move(metrics)),
        region_(std::move(region)),
        along_(std::move(along)),
        spread_(spread) {}
  std::string_view type_name() const override { return "metrics"; }
  std::string describe() const override;
  std::optional<lang::Record> to_record() const override;
  const geom::MeshMetrics& metrics() const { return metrics_; }

 private:
  geom::MeshMetrics metrics_;
  std::string region_;  // "whole mesh", "grid region (960 faces)"
  std::optional<geom::AlongFeatureVariation> along_;
  std::optional<geom::SampleNormalSpread> spread_;
};

}  // namespace fishbone::stdlib
