#pragma once
// Stable time step of the explicit scheme. Every element gives links (stiffness and damping
// couplings between two points) at its largest tangent stiffness. The links are assembled into
// bound matrices K and C in mass-normalised coordinates and their largest eigenvalues give the
// highest frequency and decay rate of the model (exact for linear models); damping lowers the step:
// dt = (2/w)(sqrt(1 + xi^2) - xi) (Hughes, The Finite Element Method, sec. 9.2). Models with more
// free degrees of freedom than a dense eigenproblem handles cheaply use the element eigenvalue
// theorem instead (Irons 1970): each link's eigenvalue with its end masses shared among the links
// that meet there, summed per end, which is conservative but 2-4x low for chains of light bodies.
#include <string>
#include <vector>

#include "model/model.hpp"

namespace necksim {

/// One stiffness link for the estimate: a spring-like coupling between two points.
struct StiffnessLink {
  PointHandle a, b;
  Vec3 direction =
      Vec3::UnitX();  // world direction of the force (translational) or of the axis (rotational)
  bool rotational = false;  // couples rotations about `direction` (bushing rotations)
  double stiffness = 0;     // N/m or N m/rad (largest tangent)
  double damping = 0;       // N s/m or N m s/rad
  // a rate-dependent ligament (its index, else -1): extra damping of this much per newton of its
  // static force (s/m), tracked during the run instead of bounded here
  std::int32_t rate_ligament = -1;
  double rate_damping_per_newton = 0;
  std::string element;  // "spring 'k1'" for the report
};

/// Collects the links of every element family of the model at its initial configuration.
std::vector<StiffnessLink> collectStiffnessLinks(const Model& m);

/// Stable step (s) from the links, and the controlling one. Infinity when nothing limits it.
TimeStepInfo estimateStableStep(const Model& m, const std::vector<StiffnessLink>& links);

/// Explicit stable step of a mode with omega^2 <= lam (1/s^2) and decay rate <= mu (1/s):
/// (2/w)(sqrt(1 + xi^2) - xi), xi = mu / (2 w); 2/mu for a pure damper; infinity for neither.
double dampedStableStep(double lam, double mu);

/// The step the run uses: the user's `simulation.dt` if given, otherwise safety x stable, then
/// reduced so that the output interval is an integer number of steps.
TimeStepInfo chooseTimeStep(const Model& m);

}  // namespace necksim
