// Error-controlled adaptive explicit substepping of the hypoplastic rate
// equations over one step. The rates are homogeneous of degree one in D, so
// the step is integrated in the pseudo-time s in [0, 1] with the strain
// increment de = d dt: dy/ds = rate(y, de). Each substep is one step of the
// embedded Runge-Kutta pair of Bogacki & Shampine (1989), third order with a
// second-order error estimate and first-same-as-last; the relative local
// error (stress relative to max(||T||, sqrt(3) p_min), void ratio relative to
// e, intergranular strain relative to R) is held below
// integration_tolerance (local extrapolation: the third-order solution is
// kept), with the step-size control of Hairer, Norsett & Wanner (1993,
// Sect. II.4): h_new/h = 0.9 (tol/err)^(1/3) within [0.2, 4] after an
// accepted substep; after a rejected one within [0.05, 0.9], with the
// exponent 1/3 replaced, on a repeated rejection, by the one observed
// between the two trials (the error falls like h^1.1 where rho^beta_r is
// singular; the h^3 prediction then costs a chain of rejections). The
// intergranular strain must be part of the error norm: its evolution is not
// smooth (rho^beta_r at rho -> 0, the switch of delta^:D), and the embedded
// estimate of the stress alone misses the error this causes (measured: 5e-3
// relative stress error for a 1e-3 increment at tolerance 1e-6).
//
// Tension cut-off: a substep whose stages leave the admissible stress
// domain (mean pressure below minimum_pressure, or outside the domain where F
// is defined) is rejected and shortened. When a substep of size
// minimum_substep still leaves it, the grain skeleton has lost contact: the
// stress is set to the isotropic state -p_min I and held there for the rest
// of the step (T° = 0), while e and delta keep evolving with D. A substep of
// size minimum_substep that is admissible but too inaccurate fails with
// MIXTURE_ERROR_NOT_CONVERGED, and so does a step that leads to states where
// the model is not defined at all (void ratio <= 0, non-finite rates):
// these are not a loss of contact. A step that needs more than 100000
// substeps (accepted and rejected) fails the same way: the work of a step
// is bounded whatever the tolerance.
#pragma once

#include <vector>

#include "models/hypoplastic_rate.hpp"

namespace mixture::hypoplastic {

/// The accepted substeps of one adaptive integration, to replay it.
struct SubstepPlan {
  std::vector<double> sizes;  ///< accepted substep sizes, fractions of the step, summing to 1
  /// Number of substeps accepted before the skeleton lost contact (tension
  /// cut-off); -1 if it did not.
  int contact_lost_after = -1;
};

/// Counters of one adaptive integration.
struct SubstepStatistics {
  int accepted = 0;
  int rejected = 0;
};

/// Integrates y from s = 0 to 1 under the strain increment. `start` must be
/// admissible (evaluate_response true). Records the accepted substeps in
/// *plan and the counters in *statistics when these are not null. Throws
/// mixture::Error(MIXTURE_ERROR_NOT_CONVERGED) as described above.
State integrate_adaptive(const Constants& c, const State& start, const Tensor4& strain_increment,
                         SubstepPlan* plan, SubstepStatistics* statistics);

/// Replays a plan without error control: the same substep sizes, the contact
/// loss after the same substep (or earlier, where a stage of the replay is
/// not admissible). A smooth function of the strain increment for a fixed
/// plan, which is what the numerical tangent differentiates; with a uniform
/// plan it is the fixed-step Bogacki-Shampine method.
State integrate_planned(const Constants& c, const State& start, const Tensor4& strain_increment,
                        const SubstepPlan& plan);

}  // namespace mixture::hypoplastic
