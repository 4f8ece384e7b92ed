// The one interruption mechanism (interrupt.hpp): every long loop stops at the check where it
// is asked to, on every path, and the scopes nest and unwind. Deterministic: a run is stopped
// at its n-th interruption check (or n-th progress call), never at a wall-clock time, so these
// tests give the same result on a loaded machine and beside other tests.
#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <csignal>
#include <string>

#include "dipte/aero/panel_aero.hpp"
#include "dipte/aero/shadowing.hpp"
#include "dipte/aero/shapes.hpp"
#include "dipte/basis_fit.hpp"
#include "dipte/family.hpp"
#include "dipte/interrupt.hpp"
#include "dipte/margin.hpp"
#include "dipte/mission.hpp"
#include "dipte/model_spec.hpp"
#include "dipte/pitch.hpp"
#include "dipte/sweep.hpp"

using namespace dipte;

namespace {

volatile std::sig_atomic_t received = 0;
void on_usr1(int) { received = 1; }

// The interruption checks `work` makes, on every thread (counted by the test hook).
template <class Work>
long checks_of(Work work) {
  test_hook::signal_at_check(LONG_MAX, SIGUSR1);  // counting only
  work();
  return test_hook::signal_at_check(0, 0);
}

// Runs `work` (far longer than n checks) with SIGUSR1 raised at its n-th interruption check,
// on whichever thread makes it, under a scope that asks at every check of the calling thread
// whether the signal came: it must throw Cancelled from the loop `what` (or one of `or_what`).
// Returns the checks made in all: n, plus those the other threads made before they stopped.
template <class Work>
long stopped_at(long n, Work work, const std::vector<std::string>& what) {
  received = 0;
  const auto previous = std::signal(SIGUSR1, on_usr1);
  long made = 0;
  {
    const InterruptScope scope([] { return received == 0; }, 0.0);
    test_hook::signal_at_check(n, SIGUSR1);
    try {
      work();
      ADD_FAILURE() << what[0] << ": finished instead of stopping at check " << n;
    } catch (const Cancelled& e) {
      const std::string message = e.what();
      bool known = false;
      for (const std::string& w : what) known |= message == w + " interrupted";
      EXPECT_TRUE(known) << message;
    }
    made = test_hook::signal_at_check(0, 0);
  }
  std::signal(SIGUSR1, previous);
  EXPECT_EQ(received, 1) << "the signal was raised at check " << n;
  EXPECT_GE(made, n);
  return made;
}

}  // namespace

TEST(Interrupt, NoScopeNoEffectAndScopesNest) {
  EXPECT_NO_THROW(check_interrupt("work"));
  {
    const InterruptScope stop([] { return false; }, 0.0);
    EXPECT_THROW(check_interrupt("work"), Cancelled);
    {
      const InterruptScope go_on([] { return true; }, 0.0);
      EXPECT_NO_THROW(check_interrupt("work"));  // the innermost scope is asked
    }
    EXPECT_THROW(check_interrupt("work"), Cancelled);  // and the outer one again after it
  }
  EXPECT_NO_THROW(check_interrupt("work"));
}

TEST(Interrupt, TheIntervalLimitsTheQuestions) {
  int asked = 0;
  const InterruptScope scope([&] { return ++asked, true; }, 3600.0);
  for (int i = 0; i < 1000; ++i) check_interrupt("work");
  EXPECT_EQ(asked, 0);  // an hour has not passed
}

TEST(Interrupt, OnceStoppedAScopeStaysStoppedWithoutAskingAgain) {
  int asked = 0;
  const InterruptScope scope([&] { return ++asked, false; }, 0.0);
  EXPECT_THROW(check_interrupt("work"), Cancelled);
  EXPECT_THROW(check_interrupt("work"), Cancelled);
  EXPECT_EQ(asked, 1);  // Python's handler ran once; its exception must not be run over
}

TEST(Interrupt, AScopeAskedAtEveryCheckStopsAtTheNthExactly) {
  // The mechanism the tests below rest on: with interval 0 the n-th question is the n-th check.
  int asked = 0;
  const InterruptScope scope([&] { return ++asked < 7; }, 0.0);
  for (int i = 0; i < 6; ++i) EXPECT_NO_THROW(check_interrupt("work"));
  EXPECT_THROW(check_interrupt("work"), Cancelled);
  EXPECT_EQ(asked, 7);
}

TEST(Interrupt, AFitOfAMillionSamplesStops) {
  // One least-squares solve of 1e6 x 21: the blocked QR is asked between blocks.
  const double T = 5000;
  const Eigen::ArrayXd t = Eigen::ArrayXd::LinSpaced(1000000, 0, T * (1 - 1e-6));
  const Eigen::ArrayXd y = (2 * 3.141592653589793 * t / T).cos().exp();
  for (long n : {1L, 2L, 25L}) EXPECT_EQ(stopped_at(n, [&] { fit_basis(t, y, T); }, {"fit"}), n);
}

TEST(Interrupt, AFitReportsItsSolvesAndCanBeCancelled) {
  const double T = 5000;
  const Eigen::ArrayXd t = Eigen::ArrayXd::LinSpaced(400, 0, T * (1 - 1.0 / 400));
  const Eigen::ArrayXd y = (2 * 3.141592653589793 * t / T).cos().exp();
  std::size_t last = 0, total = 0;
  const BasisFit fit = fit_basis(t, y, T, {}, [&](std::size_t done, std::size_t of) {
    EXPECT_EQ(done, last + 1);
    EXPECT_LE(done, of);
    last = done, total = of;
    return true;
  });
  EXPECT_EQ(last, static_cast<std::size_t>(fit.fits_evaluated));
  EXPECT_GE(total, last);
  EXPECT_LE(total, last + 2u);  // the estimate before the search: the bracket decides the last two
  // Cancelled at the 5th progress call: no 6th call is made.
  std::size_t calls = 0;
  EXPECT_THROW(fit_basis(t, y, T, {}, [&](std::size_t done, std::size_t) { return ++calls, done < 5; }), Cancelled);
  EXPECT_EQ(calls, 5u);
}

TEST(Interrupt, AChartOverOrbitsWithFitsStopsOnEveryThread) {
  // One fit source per apogee (a group each, spread over the threads): the signal raised on a
  // worker in the middle of its group's fits stops the chart too, not only one on the
  // calling thread.
  DipteChartSpec s;
  s.model.source = "fit";
  s.model.fit.samples = 100000;
  s.options.threads = 2;
  s.axes = {linear_axis("apogee_km", 400, 900, 64), linear_axis("cma", -3, -1, 2)};
  for (long n : {1L, 40L, 150L}) stopped_at(n, [&] { sweep_dipte(s); }, {"fit", "sweep", "orbit sampling"});
}

TEST(Interrupt, AChartOnTheCvodePathStops) {
  DipteChartSpec s;
  s.options.path = SweepPath::cvode;
  s.options.threads = 1;
  s.axes = {linear_axis("cma", -9, -0.1, 300), linear_axis("damping_sum", -40, -0.1, 300)};
  // Asked between blocks of cells and inside each cell's integration: either may stop it.
  for (long n : {1L, 50L, 500L}) EXPECT_EQ(stopped_at(n, [&] { sweep_dipte(s); }, {"sweep", "integration"}), n);
}

TEST(Interrupt, APitchHistoryStops) {
  // A pendulum alpha'' = -alpha over 1e6 periods: bounded, and far longer than the request.
  const LinearCoefficients pendulum = [](double, double& d, double& k, double& f) { d = 0, k = -1, f = 0; };
  const Eigen::ArrayXd times = Eigen::ArrayXd::LinSpaced(200000, 0, 2e6 * 3.141592653589793);
  for (long n : {1L, 1000L}) {
    EXPECT_EQ(stopped_at(n, [&] { simulate_linear(pendulum, 0.01, 0.0, times); }, {"integration"}), n);
  }
}

TEST(Interrupt, AnAerodynamicCurveStops) {
  aero::Box box;
  box.divisions = 20;
  const aero::PanelAero a(aero::box_mesh(box), aero::AeroOptions{});
  const Eigen::VectorXd alpha = Eigen::VectorXd::LinSpaced(200000, -3.1, 3.1);
  for (long n : {1L, 30L}) EXPECT_EQ(stopped_at(n, [&] { a.curve(alpha, true, 1); }, {"aerodynamic curve"}), n);
}

TEST(Interrupt, TheShadowingHierarchyChecksInProportionToItsTriangles) {
  // The build's passes (bounds, binning, the partition of each node, the planes of coplanar
  // runs, the final copies) visit every triangle about once per level: a check per 65536
  // visits at least means at least (levels x triangles / 65536) checks, and four times the
  // triangles gives at least three times the checks.
  aero::Box small, large;
  small.divisions = 60;   // 43200 triangles
  large.divisions = 120;  // 172800 triangles
  const aero::TriangleMesh a = aero::box_mesh(small), b = aero::box_mesh(large);
  const long small_checks = checks_of([&] { aero::Bvh{a}; });
  const long large_checks = checks_of([&] { aero::Bvh{b}; });
  EXPECT_GE(small_checks, static_cast<long>(a.size() / 65536));
  EXPECT_GE(large_checks, 3 * small_checks) << small_checks << " then " << large_checks;
  // And it stops at any of them: the first, one in the middle, the last.
  for (long n : {1L, large_checks / 2, large_checks}) {
    EXPECT_EQ(stopped_at(n, [&] { aero::Bvh{b}; }, {"shadowing set-up", "mesh check"}), n);
  }
}

TEST(Interrupt, AMarginOverAnOrbitParameterStopsBetweenTabulations) {
  // An orbit parameter re-tabulates the model at each value (a source per apogee): a check
  // before each tabulation and each Floquet solve after the first, not one per round of
  // values, so the run stops at any of them, in its first round as in a later one.
  const DipteFamily family{ModelSpec{}};
  const long checks = checks_of([&] { stability_margin(family, "apogee_km", 20.0); });
  EXPECT_GE(checks, 2 * 4) << "two per value of the first round at least";
  for (long n : {1L, 2L, 3L, checks / 2}) {
    EXPECT_EQ(stopped_at(n, [&] { stability_margin(family, "apogee_km", 20.0); },
                         {"stability regions", "orbit sampling", "integration"}),
              n);
  }
}

TEST(Interrupt, AMissionChecksBeforeEveryOrbitsVerdict) {
  // The verdicts come after the decay, one Floquet solve per orbit (5 ms each, more under
  // load): a check before each of them, not one per block of orbits, so a run makes at least
  // as many checks as it has orbits and stops at any of the last ones (inside the verdicts).
  MissionOptions o;
  o.mass = 0.15;  // a fast decay: about a hundred orbits
  o.threads = 1;
  const ModelSpec spec;
  std::size_t orbits = 0;
  const long checks = checks_of([&] { orbits = run_mission(spec, o).orbits(); });
  ASSERT_GT(orbits, 16u);
  EXPECT_GE(checks, static_cast<long>(orbits)) << checks << " checks for " << orbits << " orbits";
  // (Once per block of 16 the last orbits / 2 checks would reach back into the decay.)
  for (long n : {checks - static_cast<long>(orbits) / 2, checks - 1, checks}) {
    EXPECT_EQ(stopped_at(n, [&] { (void)run_mission(spec, o); }, {"mission", "integration", "orbit sampling"}), n);
  }
}
