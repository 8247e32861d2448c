#pragma once
// Limit equilibrium of a segmental (stacked-block) retaining wall: Coulomb's trial wedge (Coulomb
// 1776) behind the stepped, battered wall of the six-block benchmark, and the factors of safety for
// sliding at the base and at every course interface and for overturning about the toe (the NCMA
// segmental wall checks). Derivation, sign conventions and idealisations: analysis/README.md,
// "Limit equilibrium of the stepped wall". 2D, per metre of wall; SI units (m, N/m^3, N/m).
//
// Frame: soil on the LEFT (smaller x), base y = 0, the wall's outward direction is +x. Course k
// (k = 0 at the bottom) spans x in [heel_x - k setback, heel_x - k setback + block_width],
// y in [k block_height, (k + 1) block_height]; the soil surface is at the top of the top course.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace sph::analysis {

// Active earth pressure coefficient of Rankine (1857) for a smooth vertical back and a horizontal
// surface: Ka = tan^2(45 deg - phi/2). Radians.
double rankine_ka(double phi);

// Coulomb's closed form (README eq. LE-3, Craig's form) of the active thrust P = Ka gamma H^2 / 2 on a
// back at alpha to the horizontal, measured through the soil side, so alpha = 90 deg is vertical and
// alpha < 90 deg is a back leaning over the soil; surface at beta; wall friction delta):
//   Ka = [ sin(alpha - phi) / sin(alpha) / ( sqrt(sin(alpha + delta))
//          + sqrt( sin(phi + delta) sin(phi - beta) / sin(alpha - beta) ) ) ]^2.
// Radians. Throws InputError outside 0 < phi < pi/2, delta >= 0, 0 <= beta <= phi, phi < alpha < pi.
double coulomb_ka(double phi, double delta, double alpha, double beta = 0);

// Mononobe-Okabe's closed form (Okabe 1926, Mononobe & Matsuo 1929; Kramer 1996 eq. 11.9) of the
// active thrust P = K_AE gamma H^2 / 2 with a horizontal seismic coefficient kh (no vertical one),
// back at theta from the vertical (theta > 0: the back's foot lies under the soil, as Kramer
// draws it), surface at beta, wall friction delta:
//   K_AE = cos^2(phi - theta - psi) / ( cos psi cos^2 theta cos(delta + theta + psi)
//          [1 + sqrt( sin(delta + phi) sin(phi - beta - psi) / (cos(delta + theta + psi) cos(beta - theta)) )]^2 ),
// psi = atan kh. Radians. Throws InputError unless 0 <= psi < phi - beta.
double mononobe_okabe_kae(double phi, double delta, double kh, double theta = 0, double beta = 0);

struct Point2 {
  double x = 0, y = 0;
};

// Area of a simple polygon (shoelace formula), any orientation.
double polygon_area(const std::vector<Point2>& polygon);

// One trial wedge problem: cohesionless soil, horizontal surface at surface_y, no surcharge. The
// wall side of the wedge is the polyline `back`, from the heel (back.front(), where the planar slip
// surface starts) up to the surface (back.back().y == surface_y), with the soil on its -x side. The
// slip plane rises from the heel into the soil at rho to the horizontal. The thrust the soil puts
// on the wall acts at `delta` to the normal of a plane at `omega` from the vertical (omega > 0: the
// plane's top leans over the soil); for a straight back omega is its batter, for the stepped face
// the thrust acts on the vertical block faces (omega = 0).
struct WedgeProblem {
  std::vector<Point2> back;
  double phi = 0;          // rad
  double delta = 0;        // rad
  double omega = 0;        // rad
  double unit_weight = 0;  // N/m^3
  // Pseudo-static seismic coefficient (Mononobe-Okabe): a horizontal inertial force kh W on the
  // wedge, toward the wall (+x); 0 <= kh < tan(phi).
  double kh = 0;
};

struct WedgeResult {
  double thrust = 0;     // maximum over rho of P(rho), N/m
  double rho = 0;        // rad, the critical slip angle
  double weight = 0;     // N/m, the critical wedge's weight
  double rho_min = 0, rho_max = 0;  // the search interval (rad)
  bool interior = true;  // false: the maximum lies at rho_max (the plane touches the back)
  int iterations = 0;    // of gsl_min_fminimizer_brent
};

// P(rho) = W(rho) sin(rho - phi + psi) / (cos psi cos(rho - phi - delta + omega)), psi = atan kh:
// the closed force triangle of weight (with its inertial force kh W, the resultant W / cos psi at
// psi from the vertical), slip-plane reaction (at phi to its normal) and wall thrust (README eqs
// LE-2, LE-9); kh = 0 is Coulomb's static wedge.
double wedge_thrust(const WedgeProblem& problem, double rho, double* weight = nullptr);

// max over rho of wedge_thrust, by gsl_min_fminimizer_brent on -P bracketed by a coarse scan.
// rho runs over (phi, rho_max), rho_max the steepest plane that stays on the soil side of every
// vertex of the back and keeps the force triangle closed (README). Throws InputError on a bad back.
WedgeResult trial_wedge(const WedgeProblem& problem);

// ---- The segmental wall ----

struct SegmentalWall {
  int courses = 6;                    // n; the soil surface is at n block_height (README: H = 0.025 n)
  double block_width = 0.032;         // m (paper)
  double block_height = 0.025;        // m (paper)
  double setback = 0.013;             // m per course toward the soil (paper: 1.9 cm overlap)
  double heel_x = 0.500;              // m, inner face of the bottom course (scene)
  double block_unit_weight = 26.5e3;  // N/m^3 (paper, aluminium)
  double phi = 0;                     // rad, soil friction angle
  double soil_unit_weight = 23e3;     // N/m^3 (paper)
  double mu_block_block = 0.62, mu_block_base = 0.60, mu_block_soil = 0.56;  // (paper)
  // Pseudo-static seismic coefficient: the base accelerates toward the soil at kh g, so the wedge,
  // the blocks and the soil moving with them feel kh times their weight outward (+x).
  double kh = 0;
};

// The idealisations of the stepped back (README, "Idealisations").
enum class Idealisation {
  battered_back,      // (a) straight virtual back through the heels, batter atan(setback/height),
                      //     delta = wall friction, weight of the blocks only
  vertical_back_phi,  // (b) vertical virtual back through the heel of the top course, delta = phi,
                      //     soil under the set-backs moves with the wall
  stepped_face,       // (c) the real stepped face: polygon wedge, thrust on the vertical block faces
                      //     with delta = wall friction, set-back undersides unloaded
  rankine_back        // (d) as (b) with delta = 0 (Rankine's stress on a vertical plane)
};
constexpr Idealisation kIdealisations[] = {Idealisation::battered_back, Idealisation::vertical_back_phi,
                                           Idealisation::stepped_face, Idealisation::rankine_back};
const char* to_string(Idealisation i);

// delta = min(atan(mu_block_soil), phi): the wall friction cannot exceed the soil's own (README).
double wall_friction_angle(const SegmentalWall& wall);

// The checks of the part of the wall above interface j (j = 0: the base; j >= 1: between course
// j - 1 and course j): courses j..n-1, the soil retained above y = j block_height.
struct InterfaceCheck {
  int interface = 0;
  double retained_height = 0;  // m
  double thrust = 0;           // N/m, the critical wedge's thrust on the part
  double slip_angle = 0;       // rad
  bool wedge_interior = true;  // see WedgeResult::interior
  double force_out = 0;        // N/m, horizontal component of the thrust, +x (out of the soil)
  double force_down = 0;       // N/m, vertical component, + downward (< 0: the thrust lifts)
  double block_weight = 0;     // N/m
  double soil_weight = 0;      // N/m, soil moving with the wall (idealisations b, d)
  double mu = 0;               // friction of the interface
  double fs_sliding = 0;       // mu (W + force_down) / force_out (0 if the normal force is not compressive)
  double moment_resisting = 0, moment_overturning = 0;  // N m/m about the toe
  double fs_overturning = 0;   // moment_resisting / moment_overturning
};

struct WallResult {
  Idealisation idealisation = Idealisation::battered_back;
  int courses = 0;
  double delta = 0;                       // rad, the wall friction used on the back
  std::vector<InterfaceCheck> interfaces;  // j = 0..n-1
  double fs_sliding = 0;       // minimum over the interfaces
  int sliding_interface = 0;   // where it is reached
  double fs_overturning = 0;   // minimum over the interfaces
  int overturning_interface = 0;
};

// Every check of every interface of the wall under one idealisation. Throws InputError for a wall
// that is not physical (courses < 1, non-positive sizes, setback >= block_width, phi out of (0, 90)).
WallResult analyse_wall(const SegmentalWall& wall, Idealisation idealisation);

// The virtual back (or the stepped face) from the heel at interface j up to the surface, and the
// force direction's omega, for an idealisation (used by analyse_wall; exposed for the tests).
WedgeProblem wall_wedge(const SegmentalWall& wall, Idealisation idealisation, int interface);

// Weight of the soil between the vertical virtual back through the heel of the top course and the
// stepped face, above interface j (idealisations b, d), N/m (README eq. LE-8).
double caught_soil_weight(const SegmentalWall& wall, int interface);

// The critical number of courses: the smallest n with FS_sliding < 1 under an idealisation,
// searched up to max_courses (NaN when none is found).
double critical_courses(SegmentalWall wall, Idealisation idealisation, int max_courses = 60);

// The seismic coefficient at which the wall starts to slide (the smallest minimum-over-interfaces
// FS_sliding = 1), by bisection to 1e-6 in kh over [0, tan(phi)); 0 when it slides statically, NaN
// when it holds up to tan(phi) (no active wedge beyond).
double critical_kh(SegmentalWall wall, Idealisation idealisation);

nlohmann::json wall_result_json(const WallResult& r);

}  // namespace sph::analysis
