// Limit equilibrium (analysis/limit_equilibrium.hpp): the trial wedge against Rankine's and
// Coulomb's closed forms, the stepped-face geometry against hand calculations and a numerical
// integration, the wall checks against hand calculations, and FS decreasing with the wall height.
#include "analysis/limit_equilibrium.hpp"

#include "core/error.hpp"

#include <gsl/gsl_integration.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

using namespace sph::analysis;

namespace {

constexpr double deg = std::numbers::pi / 180;
// The trial wedge's maximum is found to ~1e-14 relative (Brent to 1e-7 rad at a stationary point,
// limit_equilibrium.cpp); 1e-6 is the accuracy the reference must have and leaves 8 digits of room.
constexpr double kClosedFormTol = 1e-6;

// A straight back from (0, 0) to the surface at height H, batter omega (top leaning over the soil,
// i.e. toward -x).
WedgeProblem straight_back(double H, double phi, double delta, double omega, double gamma = 1.0) {
  WedgeProblem p;
  p.back = {{0, 0}, {-H * std::tan(omega), H}};
  p.phi = phi;
  p.delta = delta;
  p.omega = omega;
  p.unit_weight = gamma;
  return p;
}

SegmentalWall paper_wall(int n) {
  SegmentalWall w;
  w.courses = n;
  w.phi = 19.8 * deg;
  return w;
}

}  // namespace

TEST(LimitEquilibrium, RankineSmoothVerticalWall) {
  // Exact value: tan^2(30 deg) = 1/3; 1e-15 is a few rounding errors of tan.
  EXPECT_NEAR(rankine_ka(30 * deg), 1.0 / 3.0, 1e-15);
  for (double phi_deg : {15.0, 19.8, 30.0, 40.0}) {
    const double phi = phi_deg * deg, H = 0.15, gamma = 23e3;
    const WedgeResult r = trial_wedge(straight_back(H, phi, 0, 0, gamma));
    const double ka = 2 * r.thrust / (gamma * H * H);
    EXPECT_NEAR(ka, rankine_ka(phi), kClosedFormTol * rankine_ka(phi)) << phi_deg;
    // Rankine's slip plane at 45 deg + phi/2; Brent's bracket is 1e-7 rad, and a flat maximum
    // pins rho only to ~sqrt(eps) relative, so 1e-6 rad.
    EXPECT_NEAR(r.rho, 45 * deg + phi / 2, 1e-6) << phi_deg;
    EXPECT_TRUE(r.interior);
    // Coulomb's form with alpha = 90 deg, delta = 0 is Rankine's (same expression, rounding only).
    EXPECT_NEAR(coulomb_ka(phi, 0, 90 * deg), rankine_ka(phi), 1e-14);
  }
}

TEST(LimitEquilibrium, CoulombClosedFormPublishedValue) {
  // phi = 30 deg, delta = 20 deg (2/3 phi), vertical back, level surface: Ka = 0.2973 in Das,
  // Principles of Geotechnical Engineering, table of Coulomb's Ka; printed to 4 decimals, so 5e-5.
  EXPECT_NEAR(coulomb_ka(30 * deg, 20 * deg, 90 * deg), 0.2973, 5e-5);
}

TEST(LimitEquilibrium, TrialWedgeMatchesCoulombInclinedBack) {
  // Inclined backs both ways (omega > 0 leans over the soil, alpha = 90 deg - omega < 90 deg),
  // delta > 0, and the benchmark's own batter atan(1.3/2.5) with delta = phi.
  struct Case {
    double phi, delta, omega;
  };
  for (const Case c : {Case{30, 20, 10}, Case{30, 20, -10}, Case{35, 15, 20}, Case{25, 25, -15},
                       Case{19.8, 19.8, std::atan(0.013 / 0.025) / deg}}) {
    const double H = 0.15, gamma = 23e3;
    const WedgeResult r = trial_wedge(straight_back(H, c.phi * deg, c.delta * deg, c.omega * deg, gamma));
    const double ka = 2 * r.thrust / (gamma * H * H);
    const double closed = coulomb_ka(c.phi * deg, c.delta * deg, (90 - c.omega) * deg);
    EXPECT_NEAR(ka, closed, kClosedFormTol * closed) << c.phi << " " << c.delta << " " << c.omega;
    EXPECT_TRUE(r.interior);
    // It is the maximum: a degree either side gives less.
    const WedgeProblem p = straight_back(H, c.phi * deg, c.delta * deg, c.omega * deg, gamma);
    EXPECT_LT(wedge_thrust(p, r.rho - 1 * deg), r.thrust);
    EXPECT_LT(wedge_thrust(p, r.rho + 1 * deg), r.thrust);
  }
}

// Mononobe-Okabe: the trial wedge with a horizontal inertial force kh W (eq. LE-9, derived in
// analysis/README.md from the rotated force triangle) against the closed form of Okabe (1926) as
// Kramer (1996) prints it, which comes from the same wedge by a different route (the rotation of
// Coulomb's closed form by psi); and at kh = 0 the closed form is Coulomb's.
TEST(LimitEquilibrium, TrialWedgeMatchesMononobeOkabe) {
  for (double theta : {-10.0, 0.0, 10.0})
    EXPECT_NEAR(mononobe_okabe_kae(30 * deg, 20 * deg, 0.0, theta * deg), coulomb_ka(30 * deg, 20 * deg, (90 + theta) * deg),
                1e-14)
        << theta;
  struct Case {
    double phi, delta, omega, kh;
  };
  for (const Case c : {Case{30, 0, 0, 0.1}, Case{30, 20, 0, 0.2}, Case{35, 15, 10, 0.15}, Case{19.8, 11, 0, 0.05},
                       Case{19.8, 19.8, std::atan(0.013 / 0.025) / deg, 0.1}}) {
    const double H = 0.15, gamma = 23e3;
    WedgeProblem p = straight_back(H, c.phi * deg, c.delta * deg, c.omega * deg, gamma);
    p.kh = c.kh;
    const WedgeResult r = trial_wedge(p);
    const double kae = 2 * r.thrust / (gamma * H * H);
    const double closed = mononobe_okabe_kae(c.phi * deg, c.delta * deg, c.kh, -c.omega * deg);
    EXPECT_NEAR(kae, closed, kClosedFormTol * closed) << c.phi << " " << c.delta << " " << c.omega << " " << c.kh;
    EXPECT_TRUE(r.interior);
    // Shaking raises the thrust: K_AE > K_A.
    EXPECT_GT(closed, coulomb_ka(c.phi * deg, c.delta * deg, (90 - c.omega) * deg));
  }
  EXPECT_THROW(mononobe_okabe_kae(20 * deg, 0, std::tan(21 * deg)), sph::InputError);
}

// The critical seismic coefficient of the paper's wall: FS_sliding = 1 there (the bisection's
// 1e-6 in kh moves FS by ~1e-5), above 1 just below it and below 1 just above.
TEST(LimitEquilibrium, CriticalSeismicCoefficient) {
  for (Idealisation i : kIdealisations) {
    SegmentalWall w = paper_wall(5);
    const double kc = critical_kh(w, i);
    ASSERT_TRUE(std::isfinite(kc)) << to_string(i);
    ASSERT_GT(kc, 0.0) << to_string(i);
    w.kh = kc;
    EXPECT_NEAR(analyse_wall(w, i).fs_sliding, 1.0, 1e-4) << to_string(i);
    w.kh = kc - 0.002;
    EXPECT_GT(analyse_wall(w, i).fs_sliding, 1.0) << to_string(i);
    w.kh = kc + 0.002;
    EXPECT_LT(analyse_wall(w, i).fs_sliding, 1.0) << to_string(i);
  }
}

TEST(LimitEquilibrium, SteppedWedgeAreaByHandAndByIntegration) {
  // Two courses, slip plane through the bottom heel at rho: the triangle (vertical through the
  // heel, plane, surface) less the overhang of course 1 (setback s by h), as long as the plane
  // passes under the heel of course 1 (rho < atan(h/s)).
  const SegmentalWall w2 = paper_wall(2);
  const double h = w2.block_height, s = w2.setback;
  const WedgeProblem p2 = wall_wedge(w2, Idealisation::stepped_face, 0);
  for (double rho_deg : {30.0, 45.0, 60.0}) {
    const double rho = rho_deg * deg;
    double weight = 0;
    wedge_thrust(p2, rho, &weight);
    const double hand = 0.5 * (2 * h) * (2 * h) / std::tan(rho) - s * h;
    // Two shoelace sums of ~1e-3 m^2: rounding 1e-16 relative; 1e-12 leaves room.
    EXPECT_NEAR(weight / w2.soil_unit_weight, hand, 1e-12 * hand) << rho_deg;
  }

  // Six courses: the polygon's area against the integral over y of the soil's width between the
  // slip plane and the stepped face (gsl_integration_qagp with the course levels as break points,
  // where the width jumps; the integrand is linear in between, so Gauss-Kronrod is exact up to
  // rounding: 1e-12 relative).
  const SegmentalWall w6 = paper_wall(6);
  struct Width {
    SegmentalWall w;
    double rho;
  };
  for (double rho_deg : {35.0, 50.0, 62.0}) {
    Width par{w6, rho_deg * deg};
    gsl_function f{[](double y, void* q) -> double {
                     const Width& c = *static_cast<Width*>(q);
                     const int k = std::min(static_cast<int>(y / c.w.block_height), c.w.courses - 1);
                     const double face = c.w.heel_x - k * c.w.setback;
                     const double plane = c.w.heel_x - y / std::tan(c.rho);
                     return face - plane;
                   },
                   &par};
    std::vector<double> pts;
    for (int k = 0; k <= w6.courses; ++k) pts.push_back(k * w6.block_height);
    std::unique_ptr<gsl_integration_workspace, decltype(&gsl_integration_workspace_free)> ws(
        gsl_integration_workspace_alloc(100), &gsl_integration_workspace_free);
    double integral = 0, err = 0;
    ASSERT_EQ(gsl_integration_qagp(&f, pts.data(), pts.size(), 0, 1e-13, 100, ws.get(), &integral, &err), 0);
    double weight = 0;
    wedge_thrust(wall_wedge(w6, Idealisation::stepped_face, 0), rho_deg * deg, &weight);
    EXPECT_NEAR(weight / w6.soil_unit_weight, integral, 1e-12 * integral) << rho_deg;
  }
}

TEST(LimitEquilibrium, OneCourseWallByHand) {
  // One course: every idealisation is a vertical back of height h (for a and c at the block's
  // face; b and d at the same face, no soil caught). Hand: P = Ka gamma h^2 / 2 (Coulomb, vertical),
  // FS_sliding = mu_base (W + P sin delta) / (P cos delta), overturning about the toe with P at h/3
  // on the face: FS_ot = (W b/2 + P sin delta b) / (P cos delta h/3).
  SegmentalWall w = paper_wall(1);
  const double h = w.block_height, b = w.block_width, g = w.soil_unit_weight;
  const double W = w.block_unit_weight * b * h;
  const double dw = std::min(std::atan(w.mu_block_soil), w.phi);
  struct Case {
    Idealisation i;
    double delta;
  };
  for (const Case c : {Case{Idealisation::stepped_face, dw}, Case{Idealisation::vertical_back_phi, w.phi},
                       Case{Idealisation::rankine_back, 0.0}}) {
    const double P = 0.5 * coulomb_ka(w.phi, c.delta, 90 * deg) * g * h * h;
    const double fs = w.mu_block_base * (W + P * std::sin(c.delta)) / (P * std::cos(c.delta));
    const double fs_ot = (W * b / 2 + P * std::sin(c.delta) * b) / (P * std::cos(c.delta) * h / 3);
    const WallResult r = analyse_wall(w, c.i);
    ASSERT_EQ(r.interfaces.size(), 1u);
    EXPECT_NEAR(r.interfaces[0].thrust, P, kClosedFormTol * P) << to_string(c.i);
    EXPECT_NEAR(r.fs_sliding, fs, kClosedFormTol * fs) << to_string(c.i);
    EXPECT_NEAR(r.fs_overturning, fs_ot, kClosedFormTol * fs_ot) << to_string(c.i);
    EXPECT_EQ(r.interfaces[0].soil_weight, 0.0);  // exactly: one course has no set-back to catch soil
  }
  // (a) one course: the back through the heel and the heel of the next course up, batter omega;
  // the thrust at (omega - delta) from the horizontal, lifting when omega > delta.
  const double om = std::atan(w.setback / h);
  const double P = 0.5 * coulomb_ka(w.phi, dw, 90 * deg - om) * g * h * h;
  const WallResult r = analyse_wall(w, Idealisation::battered_back);
  EXPECT_NEAR(r.interfaces[0].thrust, P, kClosedFormTol * P);
  const double fs = w.mu_block_base * (W - P * std::sin(om - dw)) / (P * std::cos(om - dw));
  EXPECT_NEAR(r.fs_sliding, fs, kClosedFormTol * fs);
  // Overturning: P at h/3 on the back, x = heel - s/3, lever b + s/3 of the upward component.
  const double mo = P * std::cos(om - dw) * h / 3 + P * std::sin(om - dw) * (b + w.setback / 3);
  EXPECT_NEAR(r.fs_overturning, W * b / 2 / mo, kClosedFormTol * W * b / 2 / mo);
}

TEST(LimitEquilibrium, SixCourseWallByHand) {
  const SegmentalWall w = paper_wall(6);
  const double h = w.block_height, s = w.setback, g = w.soil_unit_weight;
  // Soil under the set-backs above the base: course k holds a strip s (5 - k) by h, k = 0..5:
  // s h (5 + 4 + 3 + 2 + 1) = 15 s h. Exact sums of a few terms: 1e-12.
  EXPECT_NEAR(caught_soil_weight(w, 0), g * 15 * s * h, 1e-12 * g * 15 * s * h);
  EXPECT_NEAR(caught_soil_weight(w, 3), g * 3 * s * h, 1e-12 * g * 3 * s * h);
  // Straight backs: the wedge is self-similar, P_j ~ (H - j h)^2, and the thrust's line of action
  // is at a third of the retained height: the Rankine back's overturning moment (horizontal thrust
  // only, delta = 0) is P H/3 about the toe.
  for (Idealisation i : {Idealisation::battered_back, Idealisation::vertical_back_phi, Idealisation::rankine_back}) {
    const WallResult r = analyse_wall(w, i);
    for (const InterfaceCheck& c : r.interfaces) {
      const double ratio = (6.0 - c.interface) / 6.0;
      EXPECT_NEAR(c.thrust, r.interfaces[0].thrust * ratio * ratio, kClosedFormTol * c.thrust) << to_string(i);
    }
  }
  const WallResult d = analyse_wall(w, Idealisation::rankine_back);
  const double P = 0.5 * rankine_ka(w.phi) * g * (6 * h) * (6 * h);
  EXPECT_NEAR(d.interfaces[0].thrust, P, kClosedFormTol * P);
  EXPECT_NEAR(d.interfaces[0].moment_overturning, P * 6 * h / 3, kClosedFormTol * P * 6 * h / 3);
  const double fs = w.mu_block_base * (6 * w.block_unit_weight * w.block_width * h + g * 15 * s * h) / P;
  EXPECT_NEAR(d.interfaces[0].fs_sliding, fs, kClosedFormTol * fs);
  // The stepped face's wedge is smaller than the vertical wall's through the heel (the overhangs
  // take soil out of it) and its maximum is interior (the plane passes under every heel).
  const WallResult c = analyse_wall(w, Idealisation::stepped_face);
  const double vertical = 0.5 * coulomb_ka(w.phi, wall_friction_angle(w), 90 * deg) * g * (6 * h) * (6 * h);
  EXPECT_LT(c.interfaces[0].thrust, vertical);
  for (const InterfaceCheck& ic : c.interfaces) EXPECT_TRUE(ic.wedge_interior);
}

TEST(LimitEquilibrium, FactorOfSafetyDecreasesWithCourses) {
  for (Idealisation i : kIdealisations) {
    double prev_s = INFINITY, prev_o = INFINITY;
    for (int n = 1; n <= 12; ++n) {
      const WallResult r = analyse_wall(paper_wall(n), i);
      EXPECT_LT(r.fs_sliding, prev_s) << to_string(i) << " n = " << n;
      EXPECT_LT(r.fs_overturning, prev_o) << to_string(i) << " n = " << n;
      prev_s = r.fs_sliding;
      prev_o = r.fs_overturning;
    }
  }
}

TEST(LimitEquilibrium, RejectsBadInput) {
  SegmentalWall w = paper_wall(0);
  EXPECT_THROW(analyse_wall(w, Idealisation::stepped_face), sph::InputError);
  w = paper_wall(3);
  w.setback = w.block_width;
  EXPECT_THROW(analyse_wall(w, Idealisation::battered_back), sph::InputError);
  w = paper_wall(3);
  w.phi = 0;
  EXPECT_THROW(analyse_wall(w, Idealisation::rankine_back), sph::InputError);
  EXPECT_THROW(coulomb_ka(30 * deg, 10 * deg, 90 * deg, 35 * deg), sph::InputError);
  // A back leaning over the soil beyond 90 deg - phi leaves no admissible plane.
  EXPECT_THROW(trial_wedge(straight_back(1, 20 * deg, 0, 75 * deg)), sph::InputError);
}
