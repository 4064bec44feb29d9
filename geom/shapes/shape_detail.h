#pragma once
// Internal helpers of the shape generators (geom/shapes/shape_*.cpp; not part of the public API):
// parameter checks, grid counts for a face budget, and the mesh assembly pieces every
// generator shares (quads with a chosen diagonal, zipper strips between two rows, centre fans).
//
// Orientation convention of the assembly helpers: a row is a polyline of points with an
// increasing row parameter t; the "lower" row lies at the smaller level w, the "upper" row at
// the larger. Triangles are made counter-clockwise in the (t, w) plane; `flip` reverses them.

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "geom/mesh/errors.h"
#include "geom/mesh/mesh.h"
#include "geom/mesh/random.h"
#include "geom/shapes/shapes.h"

namespace fishbone::geom::detail {

// Throws ArgumentError "<shape>: <name> must be > 0 (got <value>)" unless value is
// finite and positive.
void require_positive(std::string_view shape, std::string_view name, double value);
// Throws ArgumentError unless the face budget is within [min_face_budget,
// max_face_budget].
void require_budget(std::string_view shape, const ShapeOptions& options);

// Along-feature spacing as a multiple of the across spacing: decimated_stretch or 1.
double along_stretch(Sampling sampling);

// A jitter offset for random sampling, in units of the local spacing: uniform in
// [-random_jitter, random_jitter). One engine draw.
double jitter(RandomEngine& engine);

// Fractional index of interior point `index` of a decimated row with fixed end points and
// phase in [0, 1): index + phase - 1/2 (stays strictly between index - 1 and index + 1).
double shifted_index(int index, double phase);

enum class Parity { any, even, odd };
struct GridCounts {
  long first = 1;
  long second = 1;
};
// Grid counts (first x second cells) for about `cells` cells whose ideal counts are
// ideal_first x ideal_second (their product is about `cells`): among counts near the ideal,
// those within 2% of `cells` and closest in aspect to the ideal win; if none is within 2%, the
// nearest cell count wins. Honors the minimums and the parity of `second`.
GridCounts choose_grid(double cells, double ideal_first, double ideal_second, long min_first,
                       long min_second, Parity second_parity);

// The grid spacing h whose face count `count_faces(h)` (non-increasing in h) is nearest the
// budget, by bisection in log h from `initial`.
double fit_spacing(std::size_t budget, double initial,
                   const std::function<std::size_t(double)>& count_faces);

// Grid counts of a shape with blend arcs: the number of segments of a blend arc and the
// spacing of everything else.
struct BlendFit {
  int segments = 1;
  double spacing = 0;
};
// Tries the blend segment counts k >= min_segments within [ideal / 3, 3 ideal + 2] (ideal: the
// caller's estimate for an isotropic mesh of the budget) whose coarsest mesh still fits the
// budget (count_faces(k, +huge spacing) <= 1.1 budget) and, for each, the spacing whose face
// count is nearest the budget (fit_spacing). The ideal spacing for k is stretch * arc_length / k
// (the blend's arc spacing times the along-feature stretch). Among fits within 10% of the budget
// the one with the smallest |log(spacing / ideal)| + 10 x relative face-count error wins (1%
// more faces weighs as much as 10% anisotropy); if none is within 10%, the nearest face count
// wins.
BlendFit fit_blend(std::size_t budget, int min_segments, double ideal_segments, double arc_length,
                   double stretch, const std::function<std::size_t(int, double)>& count_faces);

struct RowPoint {
  VertexHandle vertex;
  double parameter = 0;  // position along the row (t), increasing
};
using Row = std::vector<RowPoint>;

// A position in a patch's parameter domain (counter-clockwise there is the outward side).
struct Point2 {
  double u = 0;
  double v = 0;
};

// Adds one triangle; throws GeometryError if OpenMesh refuses it (a generator bug).
void add_triangle(Mesh& mesh, VertexHandle a, VertexHandle b, VertexHandle c, bool flip);
// A cell with corners p00, p10, p11, p01 counter-clockwise in its (u, v) domain, split along
// p00-p11, or along p10-p01 when `other_diagonal`.
void add_quad(Mesh& mesh, VertexHandle p00, VertexHandle p10, VertexHandle p11, VertexHandle p01,
              bool other_diagonal, bool flip);
// A jittered cell whose corners sit at `domain` positions (same order as the handles) in its
// parameter domain: split along the preferred diagonal (p00-p11, or p10-p01 with
// `other_diagonal`) unless that gives a triangle of non-positive area in the domain, or, when
// the exact unit normals at the corners are given, a triangle whose normal is 90 degrees or
// more away from one of its corners' normals (a chart that is not isometric, like the blend
// box's unfolding around a corner octant's centre, can fold a triangle that the domain calls
// positive); then along the other. If neither split passes the normal test (a very coarse grid
// on a curved patch), the domain-positive split that disagrees least wins. Throws GeometryError
// if neither split is positive in the domain. The jittered cell is a simple quadrilateral (each
// corner moves less than half a cell), so one of the two diagonals lies inside it.
void add_jittered_quad(Mesh& mesh, const std::array<VertexHandle, 4>& corners,
                       const std::array<Point2, 4>& domain, bool other_diagonal, bool flip,
                       const std::optional<std::array<Vec3, 4>>& normals = std::nullopt);
// Strip between two open rows whose first points are joined and whose last points are joined:
// lower.size() + upper.size() - 2 triangles.
void zip_open(Mesh& mesh, const Row& lower, const Row& upper, bool flip);
// Strip between two closed rings whose parameters are angles-like with period `period`
// (increasing, spanning less than one period): lower.size() + upper.size() triangles.
void zip_closed(Mesh& mesh, const Row& lower, const Row& upper, double period, bool flip);
// Fan from `centre` (the lower "row") to a closed ring (the upper row): ring.size() triangles.
void fan(Mesh& mesh, VertexHandle centre, const Row& ring, bool flip);

}  // namespace fishbone::geom::detail
