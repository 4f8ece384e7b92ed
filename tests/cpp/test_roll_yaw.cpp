// The linear roll-yaw model (docs/model.md, "Roll and yaw") against closed forms: the circular
// orbit's constant-coefficient characteristic equation (DeBra-Delp), the classification from
// the invariants on matrices whose multipliers are known, and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstring>
#include <vector>

#include <Eigen/Dense>

#include "dipte/errors.hpp"
#include "dipte/interrupt.hpp"
#include "dipte/model_spec.hpp"
#include "dipte/roll_yaw.hpp"

using namespace dipte;
using cd = std::complex<double>;

namespace {

// I_yy = 1 kg m^2 and (I_xx, I_zz) from k_R = (I_yy - I_zz) / I_xx, k_Y = (I_yy - I_xx) / I_zz.
Vehicle inertias(double kR, double kY) {
  Vehicle v;
  v.inertia = 1;
  v.inertia_xx = (1 - kY) / (1 - kR * kY);
  v.inertia_zz = (1 - kR) / (1 - kR * kY);
  return v;
}

// A circular 400 km orbit with every aerodynamic coefficient zero: only the gravity gradient.
PitchModel circular(const Vehicle& v) {
  ModelSpec s;
  s.apogee_km = s.perigee_km = 400;
  s.coefficients = AeroCoefficients{0, 0, 0};
  s.vehicle = v;
  return make_pitch_model(s);
}

// exp(s T) for the four roots of s^4 + b n^2 s^2 + c n^4 = 0.
std::vector<cd> debra_delp_multipliers(double kR, double kY, double n, double T) {
  const double b = 1 + 3 * kR + kR * kY, c = 4 * kR * kY;
  const cd root = std::sqrt(cd(b * b - 4 * c));
  std::vector<cd> out;
  for (cd s2 : {0.5 * (-b + root), 0.5 * (-b - root)}) {
    const cd s = std::sqrt(s2) * n;
    out.push_back(std::exp(s * T));
    out.push_back(std::exp(-s * T));
  }
  return out;
}

bool debra_delp_stable(double kR, double kY) {
  return kR * kY > 0 && 1 + 3 * kR + kR * kY > 4 * std::sqrt(kR * kY);
}

// Largest distance of the computed multipliers from the expected ones, matched greedily,
// relative to max(1, |expected|).
double multiplier_mismatch(const std::array<cd, 4>& got, std::vector<cd> expected) {
  double worst = 0;
  for (const cd& g : got) {
    auto best = std::min_element(expected.begin(), expected.end(),
                                 [&](const cd& a, const cd& b) { return std::abs(a - g) < std::abs(b - g); });
    worst = std::max(worst, std::abs(*best - g) / std::max(1.0, std::abs(*best)));
    expected.erase(best);
  }
  return worst;
}

RollYawOptions about(RollYawReference reference, SweepPath path = SweepPath::cvode) {
  RollYawOptions o;
  o.reference = reference;
  o.path = path;
  return o;
}

// The monodromy in the units its error estimate is in: rates in rad per T / (2 pi).
Eigen::Matrix4d scaled(const RollYawResult& r) {
  const Eigen::Vector4d unit(1, 1, 2 * M_PI / r.period, 2 * M_PI / r.period);
  return unit.cwiseInverse().asDiagonal() * r.monodromy * unit.asDiagonal();
}

// Bauer-Fike: a perturbation E of a diagonalisable M = V L V^-1 moves each eigenvalue by at most
// cond_2(V) ||E||_2, and ||E||_2 <= 4 max |E_ij| for 4 x 4: the multipliers' bound from an
// entry bound e.
double multiplier_bound(const Eigen::Matrix4d& M, double e) {
  Eigen::EigenSolver<Eigen::Matrix4d> eig(M);
  const Eigen::JacobiSVD<Eigen::Matrix4cd> svd(eig.eigenvectors());
  const auto sv = svd.singularValues();
  return sv(0) / sv(3) * 4 * e;
}

// As multiplier_mismatch, absolute.
double multiplier_distance(const std::array<cd, 4>& got, std::vector<cd> expected) {
  double worst = 0;
  for (const cd& g : got) {
    auto best = std::min_element(expected.begin(), expected.end(),
                                 [&](const cd& a, const cd& b) { return std::abs(a - g) < std::abs(b - g); });
    worst = std::max(worst, std::abs(*best - g));
    expected.erase(best);
  }
  return worst;
}

}  // namespace

TEST(RollYaw, CircularOrbitMultipliersAreDeBraDelps) {
  // (k_R, k_Y): Lagrange region (stable), the DeBra-Delp pocket (stable with both negative),
  // k_R k_Y < 0 (unstable), both negative below the pocket (unstable).
  const double cases[][2] = {{0.5, 2.0 / 3}, {-0.05, -0.9}, {-0.5, 0.25}, {-0.6, -0.4}, {0.3, -0.5}};
  for (const auto& k : cases) {
    const PitchModel m = circular(inertias(k[0], k[1]));
    const double n = m.source().orbit().mean_motion(), T = m.period();
    for (RollYawReference ref : {RollYawReference::periodic_motion, RollYawReference::alpha_zero}) {
      const RollYawResult r = roll_yaw_floquet(m, std::nullopt, about(ref));
      const auto expected = debra_delp_multipliers(k[0], k[1], n, T);
      // CVODE at rtol 1e-11 over one orbit: the estimate (against rtol 1e-9) of the entries' error
      // relative to the largest multiplier; the tight run's multipliers of these distinct roots are
      // more accurate than that.
      EXPECT_LT(r.error_estimate, 1e-7 * std::max(1.0, r.spectrum.spectral_radius)) << k[0] << " " << k[1];
      EXPECT_LT(multiplier_mismatch(r.spectrum.multipliers, expected), 1e-7) << k[0] << " " << k[1];
      EXPECT_EQ(r.spectrum.classification,
                debra_delp_stable(k[0], k[1]) ? RollYawClass::stable : RollYawClass::unstable)
          << k[0] << " " << k[1] << " " << to_string(r.spectrum.classification);
      // Liouville: det M = exp(int tr A). An error delta in M's entries (relative to |M|) moves
      // det M by about delta cond(M) relative, and cond(M) is about R^2 for a conservative
      // system's reciprocal pairs (R = 697 in the third case: det_error 5e-8 from delta ~ 1e-13).
      const double R = r.spectrum.spectral_radius;
      EXPECT_LT(r.det_error, 1e-8 * std::max(1.0, R * R)) << k[0] << " " << k[1] << " R " << R;
      EXPECT_NEAR(r.reference_max_abs_alpha, 0, 1e-9);  // no forcing on a circular orbit
    }
  }
}

TEST(RollYaw, CircularOrbitRegionCellForCell) {
  // Every cell of a 6 x 6 grid in (k_R, k_Y) against DeBra-Delp's inequalities, except cells whose
  // multipliers nearly coincide (a resonance exp(i w T) = +-1, or two pairs meeting), which
  // are boundaries: at most a few of them.
  int compared = 0;
  for (double kR = -0.95; kR < 1; kR += 0.37) {
    for (double kY = -0.93; kY < 1; kY += 0.37) {
      const PitchModel m = circular(inertias(kR, kY));
      const auto expected = debra_delp_multipliers(kR, kY, m.source().orbit().mean_motion(), m.period());
      double gap = 1e300;
      for (std::size_t i = 0; i < 4; ++i) {
        for (std::size_t j = i + 1; j < 4; ++j) gap = std::min(gap, std::abs(expected[i] - expected[j]));
      }
      if (gap < 1e-3) continue;
      const RollYawResult r = roll_yaw_floquet(m, std::nullopt, about(RollYawReference::alpha_zero));
      EXPECT_EQ(r.spectrum.classification == RollYawClass::stable, debra_delp_stable(kR, kY))
          << kR << " " << kY << " " << to_string(r.spectrum.classification);
      ++compared;
    }
  }
  EXPECT_GE(compared, 32);
}

TEST(RollYawFast, CircularOrbitMultipliersAreDeBraDelps) {
  // The fast path's multipliers against exp(s T) of the closed form, within the Bauer-Fike bound
  // of its own error estimate (of the scaled monodromy, whose eigenvalues are the multipliers).
  const double cases[][2] = {{0.5, 2.0 / 3}, {-0.05, -0.9}, {-0.5, 0.25}, {-0.6, -0.4}, {0.3, -0.5}, {0.9, 0.2}};
  for (const auto& k : cases) {
    const PitchModel m = circular(inertias(k[0], k[1]));
    const double n = m.source().orbit().mean_motion(), T = m.period();
    for (RollYawReference ref : {RollYawReference::periodic_motion, RollYawReference::alpha_zero}) {
      const RollYawResult r = roll_yaw_floquet(m, std::nullopt, about(ref, SweepPath::fast));
      EXPECT_EQ(r.path, SweepPath::fast);
      EXPECT_GT(r.steps, 0);
      const auto expected = debra_delp_multipliers(k[0], k[1], n, T);
      const double bound = multiplier_bound(scaled(r), r.error_estimate);
      EXPECT_LE(multiplier_distance(r.spectrum.multipliers, expected), bound)
          << k[0] << " " << k[1] << " estimate " << r.error_estimate;
      EXPECT_LT(r.error_estimate, 1e-8 * std::max(1.0, r.spectrum.spectral_radius)) << k[0] << " " << k[1];
      EXPECT_EQ(r.spectrum.classification,
                debra_delp_stable(k[0], k[1]) ? RollYawClass::stable : RollYawClass::unstable)
          << k[0] << " " << k[1] << " " << to_string(r.spectrum.classification);
      EXPECT_NEAR(r.reference_max_abs_alpha, 0, 1e-9);
    }
  }
}

TEST(RollYawFast, AgreesWithCvodeWithinTheEstimates) {
  // At points of an eccentric orbit with aerodynamics (the default vehicle and orbit, the
  // inertias, C_m alpha and the perigee varied), about both references, against CVODE at
  // rtol 1e-13 (its estimate from a run at 1e-11): every entry of the scaled monodromy within the
  // sum of the two paths' estimates (each meant as a bound), and the same class wherever both
  // decide one (not boundary). (At the point default, rtol 1e-11, CVODE's tolerance tau is 20
  // times wider and some of these cells, 1e-8 to 3e-7 off the circle, read stable or boundary
  // there: the fast path's resolves them as the tight run does.)
  struct Case { double ixx, izz, cma, perigee; };
  // (I_xx, I_zz scales: a rigid body's inertias, |I_zz - I_xx| <= J <= I_xx + I_zz, at the default J.)
  const Case cases[] = {{1.0, 1.0, 0, 0},    {1.5, 1.1, 0, 0},   {1.2, 0.95, -5, 0}, {0.9, 1.05, -2, 220},
                        {1.1, 1.15, -8, 250}, {2.0, 0.85, -1, 0}, {1.0, 0.9, -3, 240}};
  int compared = 0;
  for (const Case& c : cases) {
    ModelSpec s;
    s.vehicle.inertia_xx *= c.ixx, s.vehicle.inertia_zz *= c.izz;
    if (c.cma != 0) s.coefficients.cma = c.cma;
    if (c.perigee != 0) s.perigee_km = c.perigee;
    const PitchModel m = make_pitch_model(s);
    for (RollYawReference ref : {RollYawReference::periodic_motion, RollYawReference::alpha_zero}) {
      RollYawOptions tight = about(ref);
      tight.integrator = IntegratorOptions{Method::adams, 1e-13, 1e-15, 1000000};
      const RollYawResult fast = roll_yaw_floquet(m, std::nullopt, about(ref, SweepPath::fast));
      const RollYawResult slow = roll_yaw_floquet(m, std::nullopt, tight);
      const double allowed = fast.error_estimate + slow.error_estimate;
      EXPECT_LE((scaled(fast) - scaled(slow)).cwiseAbs().maxCoeff(), allowed)
          << c.ixx << " " << c.izz << " " << c.cma << " " << c.perigee << " " << to_string(ref) << " fast "
          << fast.error_estimate << " cvode " << slow.error_estimate;
      if (fast.spectrum.classification != RollYawClass::boundary &&
          slow.spectrum.classification != RollYawClass::boundary) {
        EXPECT_EQ(fast.spectrum.classification, slow.spectrum.classification)
            << c.ixx << " " << c.izz << " " << c.cma << " " << c.perigee << " " << to_string(ref);
      }
      // Liouville on the fast path: det M against exp(int tr A), within the estimate's effect on
      // det (4 e ||M||^3 to first order, the entries' error e).
      const double norm = scaled(fast).cwiseAbs().rowwise().sum().maxCoeff();
      EXPECT_LE(fast.det_error, 16 * fast.error_estimate * std::pow(1 + norm, 3) + 1e-13);
      EXPECT_NEAR(fast.damping_integral, slow.damping_integral, 1e-9 * (1 + std::abs(slow.damping_integral)));
      ++compared;
    }
  }
  EXPECT_EQ(compared, 14);
}

TEST(RollYawFast, ChartReproducesDeBraDelpsRegionCellForCell) {
  // A fast-path chart over the registry's inertia_xx and inertia_zz at I_yy = 1 kg m^2 on the
  // circular orbit: every cell whose multipliers are not nearly repeated has DeBra-Delp's verdict.
  ModelSpec s;
  s.apogee_km = s.perigee_km = 400;
  s.coefficients = AeroCoefficients{0, 0, 0};
  s.vehicle = inertias(0.5, 2.0 / 3);
  std::vector<double> ixx, izz;
  for (int i = 0; i < 7; ++i) ixx.push_back(0.5 + 0.15 * i), izz.push_back(0.6 + 0.14 * i);
  RollYawOptions o = roll_yaw_chart_options();
  o.reference = RollYawReference::alpha_zero;
  const RollYawChart chart = roll_yaw_chart(s, {{"inertia_xx", ixx}, {"inertia_zz", izz}}, std::nullopt, o);
  EXPECT_EQ(chart.path, SweepPath::fast);
  EXPECT_GT(chart.steps_per_period, 0);
  const PitchModel m = make_pitch_model(s);
  int compared = 0;
  for (std::size_t a = 0; a < ixx.size(); ++a) {
    for (std::size_t b = 0; b < izz.size(); ++b) {
      const double x = ixx[a], z = izz[b], kR = (1 - z) / x, kY = (1 - x) / z;
      const auto expected = debra_delp_multipliers(kR, kY, m.source().orbit().mean_motion(), m.period());
      double gap = 1e300;
      for (std::size_t i = 0; i < 4; ++i) {
        for (std::size_t j = i + 1; j < 4; ++j) gap = std::min(gap, std::abs(expected[i] - expected[j]));
      }
      if (gap < 1e-3) continue;
      const int got = chart.classes[a * izz.size() + b];
      EXPECT_EQ(got == static_cast<int>(RollYawClass::stable), debra_delp_stable(kR, kY)) << x << " " << z << " " << got;
      ++compared;
    }
  }
  EXPECT_GE(compared, 30);
}

TEST(RollYawFast, ChartIsTheSameForAnyThreadCountAndCancelsOnACheck) {
  ModelSpec s;
  RollYawOptions o = roll_yaw_chart_options();
  const std::vector<SweepAxis> axes{{"inertia_zz", {0.99 * s.vehicle.inertia_zz, 1.01 * s.vehicle.inertia_zz}},
                                    {"cma", {-3, -1}}};
  o.threads = 1;
  const RollYawChart one = roll_yaw_chart(s, axes, std::nullopt, o);
  o.threads = 2;
  const RollYawChart two = roll_yaw_chart(s, axes, std::nullopt, o);
  EXPECT_EQ(one.classes, two.classes);
  for (std::size_t i = 0; i < one.classes.size(); ++i) {
    EXPECT_EQ(one.spectral_radius[i], two.spectral_radius[i]);  // bit for bit
    EXPECT_EQ(one.error_estimate[i], two.error_estimate[i]);
  }
  // Cancelled through the progress callback: a Cancelled error naming the cells done.
  o.threads = 1;
  EXPECT_THROW(roll_yaw_chart(s, axes, std::nullopt, o, [](std::size_t, std::size_t) { return false; }), Cancelled);
  // The fast path without its estimate is refused, naming the option.
  o.fast.error_estimate = false;
  try {
    roll_yaw_floquet(make_pitch_model(s), std::nullopt, o);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("error_estimate"), std::string::npos) << e.what();
  }
}

TEST(RollYawFast, StabilityChartHoldsTheVerdictBesidePitchsWhenAsked) {
  // Off by default: no roll-yaw fields, the inputs as before. On: the verdict of roll_yaw_chart
  // over the same axes (the same cells, bit for bit), in the chart files too.
  DipteChartSpec spec;
  spec.axes = {{"inertia_zz", {0.95 * spec.model.vehicle.inertia_zz, 1.05 * spec.model.vehicle.inertia_zz}},
               {"cma", {-4, -2, -1}}};
  spec.options.threads = 1;
  const ChartResult plain = sweep_dipte(spec);
  EXPECT_TRUE(plain.roll_yaw_class.empty() && plain.roll_yaw_spectral_radius.empty());
  spec.roll_yaw = true;
  const ChartResult both = sweep_dipte(spec);
  EXPECT_EQ(both.phi, plain.phi);  // pitch's cells unchanged
  RollYawOptions o = roll_yaw_chart_options();
  o.threads = 1;
  const RollYawChart alone = roll_yaw_chart(spec.model, spec.axes, std::nullopt, o);
  ASSERT_EQ(both.roll_yaw_class.size(), both.cells());
  for (std::size_t i = 0; i < both.cells(); ++i) {
    EXPECT_EQ(both.roll_yaw_class[i], alone.classes[i]);
    // Equal bits, NaN where the cell has no periodic reference (class -1).
    EXPECT_EQ(std::memcmp(&both.roll_yaw_spectral_radius[i], &alone.spectral_radius[i], sizeof(double)), 0) << i;
    EXPECT_EQ(std::memcmp(&both.roll_yaw_error_estimate[i], &alone.error_estimate[i], sizeof(double)), 0) << i;
  }
  const auto has = [&](const std::string& name) {
    return std::any_of(both.inputs.begin(), both.inputs.end(), [&](const ChartInput& in) { return in.name == name; });
  };
  EXPECT_TRUE(has("roll_yaw") && has("roll_yaw_reference"));
  // A bad reference is refused before the pitch chart is computed, naming the value.
  spec.roll_yaw_reference = "alpha_one";
  try {
    sweep_dipte(spec);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("alpha_one"), std::string::npos) << e.what();
  }
}

TEST(RollYaw, DefaultInertiasAreNeutral) {
  // I_yy = I_zz: roll about the long axis has no restoring torque; the multiplier +1 repeats.
  ModelSpec s;
  const RollYawResult r = roll_yaw_floquet(make_pitch_model(s));
  EXPECT_EQ(r.spectrum.classification, RollYawClass::neutral) << to_string(r.spectrum.classification);
  EXPECT_EQ(r.spectrum.repeated, 1);
  EXPECT_GT(r.reference_max_abs_alpha, 1e-4);  // the forced pitch is a real motion
  // Circular with the default inertias: all four multipliers +1 (k_R = 0: s = 0, 0, +-i n).
  const RollYawResult c = roll_yaw_floquet(circular(Vehicle{}));
  EXPECT_EQ(c.spectrum.classification, RollYawClass::neutral);
  // I_zz 0.05 % above I_yy on the default orbit: unstable (the knife edge of docs/model.md).
  s.vehicle.inertia_zz *= 1.0005;
  EXPECT_EQ(roll_yaw_floquet(make_pitch_model(s)).spectrum.classification, RollYawClass::unstable);
}

TEST(RollYaw, ClassesFromKnownMonodromies) {
  // Block-diagonal rotations and boosts with known multipliers, conjugated by a fixed matrix.
  Eigen::Matrix4d S;
  S << 1, 0.3, -0.2, 0.1, 0.2, 1, 0.4, -0.3, -0.1, 0.2, 1, 0.5, 0.3, -0.4, 0.1, 1;
  auto conj = [&](const Eigen::Matrix4d& D) { return Eigen::Matrix4d(S * D * S.inverse()); };
  auto rot = [](double a, double scale) {
    Eigen::Matrix2d R;
    R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
    return Eigen::Matrix2d(scale * R);
  };
  auto blocks = [](const Eigen::Matrix2d& a, const Eigen::Matrix2d& b) {
    Eigen::Matrix4d D = Eigen::Matrix4d::Zero();
    D.topLeftCorner<2, 2>() = a, D.bottomRightCorner<2, 2>() = b;
    return D;
  };
  const double e = 1e-13;  // the entries' error an integration would report
  EXPECT_EQ(roll_yaw_spectrum(conj(blocks(rot(0.7, 1), rot(2.1, 1))), e).classification, RollYawClass::stable);
  EXPECT_EQ(roll_yaw_spectrum(conj(blocks(rot(0.7, 0.99), rot(2.1, 0.98))), e).classification,
            RollYawClass::asymptotically_stable);
  Eigen::Matrix2d boost;
  boost << 1.5, 0, 0, 1 / 1.5;
  EXPECT_EQ(roll_yaw_spectrum(conj(blocks(rot(0.7, 1), boost)), e).classification, RollYawClass::unstable);
  // A drifting roll: a Jordan block at +1 beside a rotation, and a perturbation of it of the
  // size of the error, whose eigenvalues split by sqrt(1e-13) ~ 3e-7 off the circle.
  Eigen::Matrix2d jordan;
  jordan << 1, 0.8, 0, 1;
  Eigen::Matrix4d drift = conj(blocks(jordan, rot(2.1, 1)));
  EXPECT_EQ(roll_yaw_spectrum(drift, e).classification, RollYawClass::neutral);
  drift(1, 0) += 1e-13;
  const RollYawSpectrum sd = roll_yaw_spectrum(drift, e);
  EXPECT_EQ(sd.classification, RollYawClass::neutral);
  EXPECT_EQ(sd.repeated, 1);
  Eigen::Matrix2d flip;
  flip << -1, 0.5, 0, -1;
  EXPECT_EQ(roll_yaw_spectrum(conj(blocks(flip, rot(1.0, 1))), e).repeated, -1);
  // Not reciprocal: a rotation beside a damped pair (det != 1): decided by the moduli.
  EXPECT_EQ(roll_yaw_spectrum(conj(blocks(rot(0.7, 1.001), rot(2.1, 0.9))), e).classification,
            RollYawClass::unstable);
  EXPECT_THROW(roll_yaw_spectrum(conj(blocks(rot(0.7, 1), rot(2.1, 1))), std::nan("")), InputError);
}

TEST(RollYaw, BadInputNamesKeyAndValue) {
  ModelSpec s;
  PitchModel m = make_pitch_model(s);
  AeroCoefficients c;
  c.cnbeta = std::nan("");
  try {
    (void)roll_yaw_terms(s.vehicle, c, s.options);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("coefficients.cnbeta = nan"), std::string::npos) << e.what();
  }
  Vehicle v;
  v.inertia_xx = 0.1;  // > J + I_zz: not a rigid body
  try {
    (void)roll_yaw_terms(v, AeroCoefficients{}, s.options);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vehicle.inertia_xx_kg_m2 = 0.1"), std::string::npos) << e.what();
  }
  s.options.forcing = Forcing::paper;
  EXPECT_THROW(roll_yaw_floquet(make_pitch_model(s)), InputError);
  EXPECT_NO_THROW(roll_yaw_floquet(make_pitch_model(s), std::nullopt, about(RollYawReference::alpha_zero)));
  EXPECT_THROW(parse_roll_yaw_reference("zero"), InputError);
}
