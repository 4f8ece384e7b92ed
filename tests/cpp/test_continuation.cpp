// Continuation of the forced periodic motion (dipte/continuation.hpp). The bifurcations it
// locates are checked where the multipliers cross +-1 by the CVODE path (another integrator
// and plain Newton at fixed parameter values, none of the continuation's code), and the
// branch against periodic_motion's natural-parameter solutions.
#include <gtest/gtest.h>

#include <cmath>

#include "dipte/continuation.hpp"
#include "dipte/errors.hpp"
#include "dipte/model_spec.hpp"

using namespace dipte;

namespace {

// phi about the periodic motion at C_ma = cma by the CVODE path, Newton from (alpha0, rate0).
double phi_cvode(ModelSpec s, double cma, double alpha0, double rate0) {
  s.coefficients.cma = cma;
  PeriodicMotionOptions o;
  o.fast = false;
  o.alpha0 = alpha0, o.alpha_rate0 = rate0;
  const PeriodicMotion m = periodic_motion(make_pitch_model(s), std::nullopt, o);
  EXPECT_TRUE(m.converged) << cma;
  EXPECT_NEAR(m.alpha0, alpha0, 1e-6) << "Newton left the branch at C_ma = " << cma;
  return m.floquet.phi;
}

}  // namespace

TEST(Continuation, BifurcationsWhereTheMultipliersCross) {
  // Below the default C_ma (-1.635) to stiffer values: out of the period-doubling region
  // through the first stable band (a multiplier through -1) to phi > 1 (one through +1), where
  // the branch turns back (a fold).
  ModelSpec s;
  s.co_rotating = false;  // the atmosphere at rest: the figures of docs/model.md
  const Continuation c = continue_periodic_motion(s, "cma", -1.84, -1.9);
  ASSERT_GE(c.points.size(), 3u);
  EXPECT_DOUBLE_EQ(c.points.front().parameter, -1.84);
  int doublings = 0, folds = 0;
  for (const Bifurcation& b : c.bifurcations) {
    SCOPED_TRACE(to_string(b.kind) + " at C_ma = " + std::to_string(b.parameter));
    const double edge = b.kind == Bifurcation::period_doubling ? -1 : 1;
    // The branch points on either side: the CVODE path's phi there is on either side of the edge.
    const ContinuationPoint &p0 = c.points[b.after], &p1 = c.points[b.after + 1];
    const double f0 = phi_cvode(s, p0.parameter, p0.alpha0, p0.alpha_rate0) - edge;
    const double f1 = phi_cvode(s, p1.parameter, p1.alpha0, p1.alpha_rate0) - edge;
    EXPECT_LT(f0 * f1, 0);
    if (b.kind == Bifurcation::period_doubling) {
      // At the located point itself (Phi_D - I is regular there): phi = -1 to the location's
      // accuracy.
      EXPECT_NEAR(phi_cvode(s, b.parameter, b.alpha0, p0.alpha_rate0), -1.0, 1e-5);
      ++doublings;
    } else if (b.kind == Bifurcation::fold) {
      // A turning point: both neighbours on the same side of it.
      EXPECT_GT((p0.parameter - b.parameter) * (p1.parameter - b.parameter), 0);
      ++folds;
    }
  }
  EXPECT_EQ(doublings, 1);
  EXPECT_EQ(folds, 1);
  // A point of the branch against the natural-parameter solution at its C_ma.
  const ContinuationPoint& p = c.points[c.points.size() / 2];
  ModelSpec at = s;
  at.coefficients.cma = p.parameter;
  PeriodicMotionOptions o;
  o.alpha0 = p.alpha0, o.alpha_rate0 = p.alpha_rate0;
  const PeriodicMotion m = periodic_motion(make_pitch_model(at), std::nullopt, o);
  ASSERT_TRUE(m.converged);
  EXPECT_NEAR(m.alpha0, p.alpha0, 1e-9);
  // The branch's phi is the h grid's, not extrapolated, on a grid fine enough for both ends:
  // within the natural solution's Richardson estimate (about twice the h grid's error).
  EXPECT_NEAR(m.floquet.phi, p.floquet.phi, m.floquet.error_estimate) << "estimate " << m.floquet.error_estimate;
}

TEST(Continuation, BadInput) {
  const ModelSpec s;
  EXPECT_THROW(continue_periodic_motion(s, "apogee_km", 700, 600), InputError);  // an orbit parameter
  EXPECT_THROW(continue_periodic_motion(s, "cmx", -1, -2), InputError);          // not a parameter
  EXPECT_THROW(continue_periodic_motion(s, "cma", -1, -1), InputError);          // no range
  ContinuationOptions o;
  o.step = 0;
  EXPECT_THROW(continue_periodic_motion(s, "cma", -1, -2, std::nullopt, o), InputError);
  o = ContinuationOptions{};
  o.motion.fast = false;
  EXPECT_THROW(continue_periodic_motion(s, "cma", -1, -2, std::nullopt, o), InputError);
  ModelSpec none = s;
  none.options.forcing = Forcing::none;
  EXPECT_THROW(continue_periodic_motion(none, "cma", -1, -2), InputError);
}
