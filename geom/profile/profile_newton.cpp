// The general profile solver: Newton's method on the Hermite conditions (end point x, y and end
// direction) in the profile's 3 unknowns (paper section 5: "we simply have to replace the generic
// Hermite interpolant").
//
// Structure used for the initial guess and the Jacobian: the end direction is linear in the turn
// angles, and for fixed turns the end point is affine in the lengths and radii (an arc of radius r
// and turn b moves the point by r times a vector that depends on b only). So the guess shares the
// remaining turn among the free turns, which meets the end direction exactly, then solves the
// end point for the lengths and radii in the (minimum-norm) least-squares sense. For the common
// profiles (one free turn, two free lengths) that guess is already the solution.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "geom/mesh/errors.h"
#include "geom/profile/profile_internal.h"

namespace fishbone::geom {

using namespace profile_detail;

namespace {

struct ElementValues {
  ElementKind kind = ElementKind::line;
  double length = 0;
  double radius = 0;
  double turn = 0;  // signed, radians
};

// The profile laid out from P1 along d1 with given values.
struct Chain {
  std::vector<SolvedElement> elements;
  std::vector<Vec2> ends;            // end point of each element
  std::vector<Vec2> end_directions;  // unit tangent at each element's end
  double heading = 0;                // total turn from d1
};

double sign(double value) {
  return value > 0 ? 1.0 : value < 0 ? -1.0 : 0.0;
}

SolvedElement lay_element(const ElementValues& values, const Vec2& start, const Vec2& direction) {
  SolvedElement element;
  element.kind = values.kind;
  element.start = start;
  element.direction = direction;
  element.centre = start;
  if (values.kind == ElementKind::line) {
    element.length = values.length;
    return element;
  }
  element.radius = values.radius;
  element.turn = values.turn;
  element.length = values.radius * std::abs(values.turn);
  if (values.radius > 0 && values.turn != 0) {
    element.centre = start + (sign(values.turn) * values.radius) * perp(direction);
  }
  return element;
}

Chain lay_chain(const HermiteProblem& problem, const std::vector<ElementValues>& values) {
  Chain chain;
  Vec2 point = problem.start;
  for (const ElementValues& value : values) {
    Vec2 direction = rotate(problem.start_direction, chain.heading);
    if (chain.heading == 0) direction = problem.start_direction;
    SolvedElement element = lay_element(value, point, direction);
    point = element_point(element, 1);
    chain.heading += element.turn;
    chain.elements.push_back(element);
    chain.ends.push_back(point);
    chain.end_directions.push_back(rotate(problem.start_direction, chain.heading));
  }
  return chain;
}

class NewtonSystem {
 public:
  NewtonSystem(const Profile& profile, const HermiteProblem& problem)
      : profile_(profile),
        problem_(problem),
        layout_(layout_unknowns(profile)),
        turn_(corner_turn(problem)),
        sense_(corner_sense(problem)),
        scale_((problem.end - problem.start).norm()) {}

  std::vector<ElementValues> values(const Eigen::Vector3d& x) const {
    std::vector<ElementValues> result;
    for (std::size_t i = 0; i < profile_.elements.size(); ++i) {
      const ElementSpec& spec = profile_.elements[i];
      ElementValues value;
      value.kind = spec.kind;
      value.length = pick(x, layout_.length[i], spec.length.value);
      value.radius = pick(x, layout_.radius[i], spec.radius.value);
      value.turn = pick(x, layout_.turn[i], sense_ * degrees_to_radians(spec.turn_degrees.value));
      result.push_back(value);
    }
    return result;
  }

  Chain chain(const Eigen::Vector3d& x) const { return lay_chain(problem_, values(x)); }

  // Scaled so that both parts are dimensionless: end point error / |P2 - P1|, angle in radians.
  Eigen::Vector3d residual(const Chain& chain) const {
    Vec2 miss = chain.ends.back() - problem_.end;
    return Eigen::Vector3d(miss[0] / scale_, miss[1] / scale_, chain.heading - turn_);
  }

  Eigen::Matrix3d jacobian(const Chain& chain) const {
    Eigen::Matrix3d jacobian = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < chain.elements.size(); ++i) {
      const SolvedElement& element = chain.elements[i];
      if (layout_.length[i] >= 0) add(jacobian, layout_.length[i], element.direction, 0);
      if (layout_.radius[i] >= 0) {
        Vec2 unit_move = sign(element.turn) * perp(element.direction - chain.end_directions[i]);
        add(jacobian, layout_.radius[i], unit_move, 0);
      }
      if (layout_.turn[i] >= 0) {
        // The arc's own end moves along its end tangent; everything after it turns about it.
        double side = element.turn != 0 ? sign(element.turn) : sense_;
        Vec2 move = (side * element.radius) * chain.end_directions[i] +
                    perp(chain.ends.back() - chain.ends[i]);
        add(jacobian, layout_.turn[i], move, 1);
      }
    }
    return jacobian;
  }

  // Starting points, best first: the remaining turn shared equally by the free turns, then (with
  // two or more free turns) the same with a quarter or half turn moved from the others to one of
  // them, which reaches the other branches (an S-shaped overshoot) when the first root has a
  // negative length. Each start meets the end direction exactly and fits the lengths and radii.
  std::vector<Eigen::Vector3d> starts() const {
    Eigen::Vector3d equal = Eigen::Vector3d::Zero();
    share_remaining_turn(equal);
    std::vector<Eigen::Vector3d> result{equal};
    std::vector<int> turns = unknowns_of(UnknownKind::turn);
    if (turns.size() >= 2) {
      std::vector<int> uses = element_counts();
      for (double shift : {0.5 * pi, -0.5 * pi, pi, -pi}) {
        for (int k : turns) {
          Eigen::Vector3d x = equal;
          int others = 0;
          for (int j : turns) others += j == k ? 0 : uses[static_cast<std::size_t>(j)];
          for (int j : turns) {
            x[j] += j == k ? shift / uses[static_cast<std::size_t>(j)] : -shift / others;
          }
          result.push_back(x);
        }
      }
    }
    for (Eigen::Vector3d& x : result) fit_scales(x);
    return result;
  }

  // The largest fraction (<= 1) of a Newton step that turns no angle by more than 45 degrees and
  // changes no length or radius by more than |P2 - P1|: far from the solution a full step can
  // jump to a remote root (arcs winding several times around).
  double step_limit(const Eigen::Vector3d& step) const {
    double fraction = 1;
    for (std::size_t k = 0; k < layout_.kinds.size(); ++k) {
      double limit = layout_.kinds[k] == UnknownKind::turn ? 0.25 * pi : scale_;
      double change = std::abs(step[static_cast<Eigen::Index>(k)]);
      if (change > limit) fraction = std::min(fraction, limit / change);
    }
    return fraction;
  }

  double scale() const { return scale_; }
  double turn() const { return turn_; }

 private:
  static double pick(const Eigen::Vector3d& x, int unknown, double fixed) {
    return unknown >= 0 ? x[unknown] : fixed;
  }

  void add(Eigen::Matrix3d& jacobian, int unknown, const Vec2& move, double turn) const {
    jacobian(0, unknown) += move[0] / scale_;
    jacobian(1, unknown) += move[1] / scale_;
    jacobian(2, unknown) += turn;
  }

  std::vector<int> unknowns_of(UnknownKind kind) const {
    std::vector<int> result;
    for (std::size_t k = 0; k < layout_.kinds.size(); ++k) {
      if (layout_.kinds[k] == kind) result.push_back(static_cast<int>(k));
    }
    return result;
  }

  // Per unknown, the number of element parameters it stands for.
  std::vector<int> element_counts() const {
    std::vector<int> counts(layout_.kinds.size(), 0);
    for (const std::vector<int>* column : {&layout_.length, &layout_.radius, &layout_.turn}) {
      for (int unknown : *column) {
        if (unknown >= 0) ++counts[static_cast<std::size_t>(unknown)];
      }
    }
    return counts;
  }

  void share_remaining_turn(Eigen::Vector3d& x) const {
    double fixed = 0;
    int free_arcs = 0;
    for (const ElementValues& value : values(x)) {
      if (value.kind == ElementKind::arc) fixed += value.turn;
    }
    for (std::size_t i = 0; i < profile_.elements.size(); ++i) {
      if (layout_.turn[i] >= 0) ++free_arcs;
    }
    // x holds 0 for every free turn here, so `fixed` is the sum of the fixed turns.
    double share = (turn_ - fixed) / static_cast<double>(free_arcs);
    for (std::size_t k = 0; k < layout_.kinds.size(); ++k) {
      if (layout_.kinds[k] == UnknownKind::turn) x[static_cast<Eigen::Index>(k)] = share;
    }
  }

  // With the turns fixed and the lengths and radii at 0, the end point is E0 + G s exactly.
  void fit_scales(Eigen::Vector3d& x) const {
    std::vector<int> scales = unknowns_of(UnknownKind::scale);
    if (scales.empty()) return;
    for (int k : scales) x[k] = 0;
    Chain at_zero = chain(x);
    Eigen::Matrix3d full = jacobian(at_zero);
    Eigen::MatrixXd g(2, static_cast<Eigen::Index>(scales.size()));
    for (std::size_t j = 0; j < scales.size(); ++j) {
      g.col(static_cast<Eigen::Index>(j)) = full.block<2, 1>(0, scales[j]);
    }
    Eigen::Vector3d miss = residual(at_zero);
    Eigen::VectorXd s = g.completeOrthogonalDecomposition().solve(-miss.head<2>());
    for (std::size_t j = 0; j < scales.size(); ++j) {
      x[scales[j]] = s[static_cast<Eigen::Index>(j)];
    }
  }

  const Profile& profile_;
  const HermiteProblem& problem_;
  UnknownLayout layout_;
  double turn_;
  double sense_;
  double scale_;
};

bool converged(const Eigen::Vector3d& residual, double tolerance) {
  return std::hypot(residual[0], residual[1]) <= tolerance && std::abs(residual[2]) <= tolerance;
}

struct Attempt {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  Eigen::Vector3d residual = Eigen::Vector3d::Zero();
  int iterations = 0;
  bool converged = false;
};

// Newton steps from `x`, limited (step_limit) and with backtracking on |F|.
Attempt newton(const NewtonSystem& system, Eigen::Vector3d x, const NewtonOptions& options) {
  Attempt attempt;
  for (int iteration = 0;; ++iteration) {
    Chain chain = system.chain(x);
    Eigen::Vector3d residual = system.residual(chain);
    attempt = Attempt{x, residual, iteration, converged(residual, options.tolerance)};
    if (attempt.converged || !residual.allFinite() || iteration >= options.max_iterations) {
      return attempt;
    }
    Eigen::Vector3d step =
        system.jacobian(chain).completeOrthogonalDecomposition().solve(-residual);
    double merit = residual.squaredNorm();
    double fraction = system.step_limit(step);
    for (int halving = 0; halving < 40; ++halving, fraction *= 0.5) {
      Eigen::Vector3d trial = system.residual(system.chain(x + fraction * step));
      if (trial.allFinite() && trial.squaredNorm() < merit) break;
    }
    x += fraction * step;
  }
}

std::string convergence_failure(const Profile& profile, const NewtonSystem& system,
                                const Attempt& attempt) {
  return fmt::format(
      "{}: the profile solver did not converge on this rib after {} Newton iterations (end point "
      "off by {}, end direction off by {} degrees; the corner turns {} degrees, the trajectories "
      "are {} apart): the profile may be unable to solve this Hermite problem",
      profile.name, attempt.iterations,
      number(std::hypot(attempt.residual[0], attempt.residual[1]) * system.scale()),
      number(radians_to_degrees(attempt.residual[2])), number(radians_to_degrees(system.turn())),
      number(system.scale()));
}

// Lengths and radii must come out >= 0 (tiny negatives, rounding at a limit, become 0) and no arc
// may wind more than once around. Returns the failure message, empty when the values are valid.
std::string check_values(const Profile& profile, const NewtonSystem& system,
                         std::vector<ElementValues>& values) {
  double slack = fit_slack * system.scale() * 10;
  for (std::size_t i = 0; i < values.size(); ++i) {
    bool line = values[i].kind == ElementKind::line;
    std::string what;
    double& value = line ? values[i].length : values[i].radius;
    if (value < 0 && value >= -slack) value = 0;
    if (value < 0) {
      what = fmt::format("{} {}", line ? "length" : "radius", number(value));
    } else if (std::abs(values[i].turn) > 2 * pi) {
      what = fmt::format("to turn {} degrees", number(radians_to_degrees(values[i].turn)));
    } else {
      continue;
    }
    return fmt::format(
        "{}: element {} ({}) would need {} on this rib: the profile does not fit (the corner "
        "turns {} degrees, the trajectories are {} apart)",
        profile.name, i + 1, line ? "line" : "arc", what, number(radians_to_degrees(system.turn())),
        number(system.scale()));
  }
  return {};
}

}  // namespace

ProfileSolution solve_profile_newton(const Profile& profile, const HermiteProblem& given,
                                     const NewtonOptions& options) {
  HermiteProblem problem = checked_problem(given);
  NewtonSystem system(profile, problem);
  // The first start's failure is reported if no start succeeds: it is the one a user would
  // expect (equal shares of the turn).
  std::string failure;
  int iterations = 0;
  for (const Eigen::Vector3d& start : system.starts()) {
    Attempt attempt = newton(system, start, options);
    iterations += attempt.iterations;
    std::string problem_found;
    std::vector<ElementValues> values = system.values(attempt.x);
    if (!attempt.converged) {
      problem_found = convergence_failure(profile, system, attempt);
    } else {
      problem_found = check_values(profile, system, values);
    }
    if (problem_found.empty()) {
      ProfileSolution solution;
      solution.profile_name = profile.name;
      solution.problem = problem;
      solution.elements = lay_chain(problem, values).elements;
      solution.method = SolveMethod::newton;
      solution.iterations = iterations;
      return solution;
    }
    if (failure.empty()) failure = problem_found;
  }
  throw GeometryError(failure);
}

}  // namespace fishbone::geom
