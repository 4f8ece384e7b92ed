// The one interruption mechanism (interrupt.hpp): every long loop stops within 0.5 s of
// being asked, on every path, and the scopes nest and unwind.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>

#include "dipte/aero/panel_aero.hpp"
#include "dipte/aero/shapes.hpp"
#include "dipte/basis_fit.hpp"
#include "dipte/interrupt.hpp"
#include "dipte/pitch.hpp"
#include "dipte/sweep.hpp"

using namespace dipte;
using Clock = std::chrono::steady_clock;

namespace {

// Runs `work`, which would take far longer than `after`, under a scope that says stop once
// `after` has passed: it must throw Cancelled from the loop `what` (or `or_what`, or
// `or_else`), within 0.5 s of the request (the promise to a user who presses Ctrl-C).
// Returns the delay [s].
template <class Work>
double delay_of_stop(Work work, const std::string& what, const std::string& or_what = "", double after = 0.15,
                     const std::string& or_else = "") {
  const auto start = Clock::now();
  const auto deadline = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(after));
  const InterruptScope scope([&] { return Clock::now() < deadline; });
  try {
    work();
    ADD_FAILURE() << what << ": finished instead of stopping";
  } catch (const Cancelled& e) {
    const std::string message = e.what();
    EXPECT_TRUE(message == what + " interrupted" || message == or_what + " interrupted" ||
                message == or_else + " interrupted")
        << message;
  }
  const double delay = std::chrono::duration<double>(Clock::now() - deadline).count();
  EXPECT_LT(delay, 0.5) << what;
  return delay;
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

TEST(Interrupt, AFitOfAMillionSamplesStops) {
  // One least-squares solve of 1e6 x 21 takes seconds: the blocked QR is asked between blocks.
  const double T = 5000;
  const Eigen::ArrayXd t = Eigen::ArrayXd::LinSpaced(1000000, 0, T * (1 - 1e-6));
  const Eigen::ArrayXd y = (2 * 3.141592653589793 * t / T).cos().exp();
  delay_of_stop([&] { fit_basis(t, y, T); }, "fit");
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
  EXPECT_THROW(fit_basis(t, y, T, {}, [](std::size_t done, std::size_t) { return done < 5; }), Cancelled);
}

TEST(Interrupt, AChartOverOrbitsWithFitsStopsOnEveryThread) {
  // One fit source per apogee (a group each, spread over the threads): a worker in the middle
  // of its group's fits stops too, not only the calling thread.
  DipteChartSpec s;
  s.model.source = "fit";
  s.model.fit.samples = 100000;
  s.options.threads = 2;
  s.axes = {linear_axis("apogee_km", 400, 900, 64), linear_axis("cma", -3, -1, 2)};
  // A fit source samples the orbit, then fits: the request may land in either, or between groups.
  delay_of_stop([&] { sweep_dipte(s); }, "fit", "sweep", 0.15, "orbit sampling");
}

TEST(Interrupt, AChartOnTheCvodePathStops) {
  DipteChartSpec s;
  s.options.path = SweepPath::cvode;
  s.axes = {linear_axis("cma", -9, -0.1, 300), linear_axis("damping_sum", -40, -0.1, 300)};
  // Asked between blocks of cells and inside each cell's integration: either may stop it.
  delay_of_stop([&] { sweep_dipte(s); }, "sweep", "integration");
}

TEST(Interrupt, APitchHistoryStops) {
  // A pendulum alpha'' = -alpha over 1e6 periods: bounded, and far longer than the request.
  const LinearCoefficients pendulum = [](double, double& d, double& k, double& f) { d = 0, k = -1, f = 0; };
  const Eigen::ArrayXd times = Eigen::ArrayXd::LinSpaced(200000, 0, 2e6 * 3.141592653589793);
  delay_of_stop([&] { simulate_linear(pendulum, 0.01, 0.0, times); }, "integration");
}

TEST(Interrupt, AnAerodynamicCurveStops) {
  aero::Box box;
  box.divisions = 20;
  const aero::PanelAero a(aero::box_mesh(box), aero::AeroOptions{});
  const Eigen::VectorXd alpha = Eigen::VectorXd::LinSpaced(200000, -3.1, 3.1);
  delay_of_stop([&] { a.curve(alpha, true, 2); }, "aerodynamic curve");
}

TEST(Interrupt, OnceStoppedAScopeStaysStoppedWithoutAskingAgain) {
  int asked = 0;
  const InterruptScope scope([&] { return ++asked, false; }, 0.0);
  EXPECT_THROW(check_interrupt("work"), Cancelled);
  EXPECT_THROW(check_interrupt("work"), Cancelled);
  EXPECT_EQ(asked, 1);  // Python's handler ran once; its exception must not be run over
}
