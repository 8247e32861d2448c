#include "contact/contact_law.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

ContactSide material_side(const Material& m) {
  ContactSide s;
  const double G = m.young / (2 * (1 + m.poisson));
  s.compliance = (1 - m.poisson * m.poisson) / m.young;
  s.shear_compliance = (2 - m.poisson) / G;
  return s;
}

double PairLaw::normal_stiffness(double delta) const { return 1.5 * K * std::sqrt(delta); }
double PairLaw::shear_stiffness(double delta) const { return 4 * G_eq * std::sqrt(delta / h_eq); }  // eq. 24 / h*

// The material part of a law: equivalent moduli and effective mass of the two sides.
static PairLaw material_law(const ContactSide& a, const ContactSide& b, double reach, double h_eq) {
  PairLaw l;
  l.reach = reach;
  l.h_eq = h_eq;
  l.E_eq = 1 / (a.compliance + b.compliance);
  l.G_eq = 1 / (a.shear_compliance + b.shear_compliance);
  l.K = l.E_eq / (3 * std::sqrt(l.h_eq));                       // eq. 20 per unit thickness
  if (std::isinf(a.mass)) l.m_eff = b.mass;
  else if (std::isinf(b.mass)) l.m_eff = a.mass;
  else l.m_eff = a.mass * b.mass / (a.mass + b.mass);
  return l;
}

PairLaw pair_law(const ContactSide& a, const ContactSide& b) {
  return material_law(a, b, 0.5 * (a.spacing + b.spacing),        // eq. 19
                      a.spacing * b.spacing / (a.spacing + b.spacing));
}

PairLaw surface_law(const ContactSide& particle, const ContactSide& body) {
  // A disc of radius s/2 against a flat: R* = s/2, and h* = 2 R* (h* of pair_law is 2 R* too).
  return material_law(particle, body, 0.5 * particle.spacing, particle.spacing);
}

ContactForce contact_force(const PairLaw& law, const ContactSide& a, const ContactSide& b,
                           const ContactParameters& p, Vec2& shear, double dt) {
  const Vec2 dx = a.x - b.x;
  const double d = dx.norm();
  if (!(d < law.reach) || d == 0.0) return {};
  return contact_force_along(law, dx / d, law.reach - d, a.v - b.v, p, shear, dt, law.m_eff);  // eq. 21 (sign as in the header)
}

ContactForce contact_force_along(const PairLaw& law, const Vec2& n, double delta, const Vec2& vrel,
                                 const ContactParameters& p, Vec2& shear, double dt, double dashpot_mass) {
  ContactForce r;
  if (!(delta > 0)) return r;
  r.active = true;
  const double vn = vrel.dot(n);
  const double kn = law.normal_stiffness(delta);
  const double cn = 2 * p.damping_ratio * std::sqrt(dashpot_mass * kn);  // eq. 22, consistent form
  const double elastic = law.K * delta * std::sqrt(delta);            // eq. 19
  r.overlap = delta;
  r.normal = std::max(0.0, elastic - cn * vn);
  r.on_a = r.normal * n;
  r.energy = 0.4 * elastic * delta;  // integral of K delta^1.5
  if (!p.friction) return r;

  // eq. 25: rotate the stored displacement into the current tangent plane, keep its length.
  const double len = shear.norm();
  Vec2 s = shear - shear.dot(n) * n;
  if (const double sl = s.norm(); sl > 0) s *= len / sl;
  const Vec2 vs = vrel - vn * n;
  s += dt * vs;
  const double ks = law.shear_stiffness(delta);
  const double cs = 2 * p.tangential_damping_ratio * std::sqrt(dashpot_mass * ks);  // eq. 26 (c_s)
  Vec2 fs = -ks * s - cs * vs;                                                   // eq. 23
  // eq. 27, static or kinetic by the slip speed (header).
  const double mu = std::isnan(p.mu_kinetic) || vs.norm() < p.stick_speed ? p.mu : p.mu_kinetic;
  const double cap = mu * r.normal;
  if (const double fl = fs.norm(); fl > cap) {
    fs *= cap / fl;
    s = -fs / ks;
    r.sliding = true;
  }
  shear = s;
  r.on_a += fs;
  r.energy += 0.5 * ks * s.squaredNorm();
  return r;
}

}  // namespace sph
