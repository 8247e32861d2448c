#pragma once
// The soft contact law of one particle pair (paper sect. 2.3, eqs 19-27), as interpreted in
// the lines below (the paper's eqs 19-27 carry slips: sign of the overlap, damping units,
// thickness convention). Everything is per unit thickness (2D plane strain).
//
//   contact when d < (h_a + h_i)/2, overlap delta = (h_a + h_i)/2 - d > 0          (eqs 19, 21)
//   1/E* = (1 - nu_a^2)/E_a + (1 - nu_i^2)/E_i,   1/G* = (2 - nu_a)/G_a + (2 - nu_i)/G_i (Mindlin)
//   h* = h_a h_i / (h_a + h_i)  (the pair's equivalent length, like R* = R_a R_i/(R_a + R_i))
//   Thickness convention: eq. 20, K3 = E* sqrt(h*)/3, gives a 3D force K3 delta^1.5 (N). A 2D pair
//   stands for a row of such contacts spaced h* apart out of plane, so per unit thickness
//     F_n = K delta^1.5 with K = K3 / h* = E* / (3 sqrt(h*))                    (N/m)     (eq. 20)
//   and likewise eq. 24: k_s = 4 G* sqrt(h* delta) / h* = 4 G* sqrt(delta / h*)     (N/m per m).
//   Damping (eqs 22, 26 slip: 2 sqrt(m K) is no damping coefficient for a delta^1.5 spring):
//     c_n = 2 zeta_n sqrt(m* k_n), k_n = dF_n/d delta = 1.5 K sqrt(delta);  c_s = 2 zeta_s sqrt(m* k_s)
//   m* = m_a m_i / (m_a + m_i); a wall's particle is infinitely heavy (m* = the other mass).
//   Between two rigid bodies the particles do not move on their own: the dashpots act on the
//   bodies' reduced mass, shared among the contact's springs (contact/body_dashpots.hpp).
//   F_n = max(0, K delta^1.5 - c_n v_n), v_n = (v_a - v_i).n, n from i to a: the dashpot never
//   pulls the pair together (no tensile contact force).
//   Tangential (friction on): delta_s += v_s dt (eq. 25), first rotated into the current tangent
//   plane keeping its length; F_s = -k_s delta_s - c_s v_s (eq. 23); if |F_s| > mu F_n then
//   F_s = mu F_n F_s/|F_s| and delta_s = -F_s / k_s (eq. 27: the spring is reset to the cap while
//   sliding, keeping its direction).
//   Static and kinetic friction (beyond the paper, which has one mu): the cap is mu_s F_n while the
//   pair's slip speed |v_s| is below stick_speed and mu_k F_n at or above it (Karnopp 1985's
//   velocity window for stick: inside it the pair sticks up to the static limit, outside it slides
//   at the kinetic one). mu_k = mu_s is eq. 27.
#include "core/particles.hpp"
#include "scene/scene.hpp"

namespace sph {

struct ContactSide {
  Vec2 x = Vec2::Zero(), v = Vec2::Zero();
  double spacing = 0;           // h of eq. 19, m
  double mass = 0;              // kg/m; infinity for a wall particle
  double compliance = 0;        // (1 - nu^2) / E, 1/Pa
  double shear_compliance = 0;  // (2 - nu) / G, 1/Pa
};

// The material part of a side (spacing, mass and kinematics are the caller's).
ContactSide material_side(const Material& m);

struct PairLaw {
  double reach = 0;  // (h_a + h_i)/2, m
  double h_eq = 0;   // h*, m
  double E_eq = 0, G_eq = 0;  // Pa
  double K = 0;      // F_n = K delta^1.5, N/m^2.5 (per unit thickness)
  double m_eff = 0;  // kg/m
  double normal_stiffness(double delta) const;  // dF_n/d delta, N/m^2
  double shear_stiffness(double delta) const;   // k_s, N/m^2
};

PairLaw pair_law(const ContactSide& a, const ContactSide& b);
// Surface model: a boundary or soil particle (a disc of radius spacing/2) against another body's
// outline, locally flat: reach = s/2, h* = s (the flat's radius is infinite).
PairLaw surface_law(const ContactSide& particle, const ContactSide& body);

struct ContactParameters {
  double damping_ratio = 0;             // zeta_n
  double tangential_damping_ratio = 0;  // zeta_s
  bool friction = false;
  double mu = 0;                        // static coefficient mu_s
  double mu_kinetic = NAN;              // mu_k <= mu_s; NaN: = mu (one coefficient, eq. 27)
  double stick_speed = 0;               // m/s: below this slip speed the static coefficient holds
};

struct ContactForce {
  bool active = false;
  Vec2 on_a = Vec2::Zero();  // force on side a (the reaction on b is -on_a), N/m
  double normal = 0;         // F_n >= 0
  double overlap = 0;        // delta
  double energy = 0;         // elastic energy stored in the springs, J/m
  bool sliding = false;
};

// `shear` is the pair's tangential spring displacement delta_s (eq. 25): read and updated when
// friction is on; ignored otherwise. dt is the step that moved the pair to its current positions.
ContactForce contact_force(const PairLaw& law, const ContactSide& a, const ContactSide& b,
                           const ContactParameters& p, Vec2& shear, double dt);
// The same law for a contact whose geometry the caller found: unit normal n (pointing toward side
// a), overlap delta (no contact unless > 0) and relative velocity v_a - v_b at the contact; the
// dashpots act on dashpot_mass (m* of eqs 22, 26) instead of law.m_eff.
ContactForce contact_force_along(const PairLaw& law, const Vec2& n, double delta, const Vec2& vrel,
                                 const ContactParameters& p, Vec2& shear, double dt, double dashpot_mass);

}  // namespace sph
