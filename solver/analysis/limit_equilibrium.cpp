#include "analysis/limit_equilibrium.hpp"

#include "core/error.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <sstream>

namespace sph::analysis {
namespace {

constexpr double kPi = std::numbers::pi;
// Coarse scan that brackets the maximum for Brent: P(rho) is smooth and single-peaked on
// (phi, rho_max) for every wedge here, so 64 intervals (< 1 deg each) bracket it with room.
constexpr int kScan = 64;
// Brent stops when the bracket is below 1e-7 rad: at the maximum dP/drho = 0, so the thrust's
// error is ~ P''/2 (1e-7)^2, about 1e-14 relative, far below the 1e-6 the tests ask for, and
// above Brent's own floor sqrt(eps) |rho| ~ 1.5e-8.
constexpr double kRhoTol = 1e-7;
constexpr int kMaxIterations = 200;

std::string num(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

void require(bool ok, const std::string& what) {
  if (!ok) throw InputError("limit_equilibrium: " + what);
}

double course_face_x(const SegmentalWall& w, int k) { return w.heel_x - k * w.setback; }

void check_wall(const SegmentalWall& w) {
  require(w.courses >= 1, "courses = " + std::to_string(w.courses) + ", must be >= 1");
  require(w.block_width > 0 && w.block_height > 0 && w.setback >= 0 && w.setback < w.block_width,
          "block_width, block_height > 0 and 0 <= setback < block_width required (got " + num(w.block_width) + ", " +
              num(w.block_height) + ", " + num(w.setback) + ")");
  require(w.block_unit_weight > 0 && w.soil_unit_weight > 0, "unit weights must be > 0");
  require(w.phi > 0 && w.phi < kPi / 2, "phi = " + num(w.phi) + " rad, must be in (0, pi/2)");
  require(w.mu_block_block > 0 && w.mu_block_base > 0 && w.mu_block_soil >= 0, "friction coefficients must be > 0");
}

struct GslFunction {
  const WedgeProblem* problem;
};

double negative_thrust(double rho, void* params) {
  return -wedge_thrust(*static_cast<GslFunction*>(params)->problem, rho);
}

}  // namespace

double rankine_ka(double phi) {
  require(phi > 0 && phi < kPi / 2, "phi = " + num(phi) + " rad, must be in (0, pi/2)");
  const double t = std::tan(kPi / 4 - phi / 2);
  return t * t;
}

double coulomb_ka(double phi, double delta, double alpha, double beta) {
  require(phi > 0 && phi < kPi / 2, "phi = " + num(phi) + " rad, must be in (0, pi/2)");
  require(delta >= 0 && beta >= 0 && beta <= phi, "need delta >= 0 and 0 <= beta <= phi");
  require(alpha > 0 && alpha < kPi && alpha > phi, "alpha = " + num(alpha) + " rad, must be in (phi, pi)");
  const double root = std::sqrt(std::sin(phi + delta) * std::sin(phi - beta) / std::sin(alpha - beta));
  const double k = std::sin(alpha - phi) / std::sin(alpha) / (std::sqrt(std::sin(alpha + delta)) + root);
  return k * k;
}

double polygon_area(const std::vector<Point2>& p) {
  double twice = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point2& a = p[i];
    const Point2& b = p[(i + 1) % p.size()];
    twice += a.x * b.y - b.x * a.y;
  }
  return std::abs(twice) / 2;
}

double wedge_thrust(const WedgeProblem& pr, double rho, double* weight) {
  const Point2 heel = pr.back.front();
  const double top = pr.back.back().y;
  // The slip plane meets the surface at x_c (soil on the -x side).
  std::vector<Point2> poly = pr.back;
  poly.push_back({heel.x - (top - heel.y) / std::tan(rho), top});
  const double w = pr.unit_weight * polygon_area(poly);
  if (weight) *weight = w;
  // README eq. LE-2: the force triangle of W, R (at phi to the slip plane's normal) and P (at delta
  // to the normal of the plane at omega).
  const double psi = std::atan(pr.kh);
  return w * std::sin(rho - pr.phi + psi) / (std::cos(psi) * std::cos(rho - pr.phi - pr.delta + pr.omega));
}

double mononobe_okabe_kae(double phi, double delta, double kh, double theta, double beta) {
  const double psi = std::atan(kh);
  require(kh >= 0 && psi < phi - beta, "kh = " + num(kh) + ": needs 0 <= atan(kh) < phi - beta (no active wedge beyond)");
  const double root = std::sqrt(std::sin(delta + phi) * std::sin(phi - beta - psi) /
                                (std::cos(delta + theta + psi) * std::cos(beta - theta)));
  const double c = std::cos(theta);
  return std::pow(std::cos(phi - theta - psi), 2) /
         (std::cos(psi) * c * c * std::cos(delta + theta + psi) * std::pow(1 + root, 2));
}

WedgeResult trial_wedge(const WedgeProblem& pr) {
  require(pr.back.size() >= 2, "the back needs at least two points");
  require(pr.phi > 0 && pr.phi < kPi / 2, "phi = " + num(pr.phi) + " rad, must be in (0, pi/2)");
  require(pr.unit_weight > 0, "unit weight must be > 0");
  const Point2 heel = pr.back.front();
  const double top = pr.back.back().y;
  require(top > heel.y, "the back must rise from the heel to the surface");
  for (std::size_t i = 1; i < pr.back.size(); ++i)
    require(pr.back[i].y >= pr.back[i - 1].y, "the back must not descend");

  require(pr.kh >= 0 && std::atan(pr.kh) < pr.phi, "kh = " + num(pr.kh) + ": needs 0 <= atan(kh) < phi");
  WedgeResult r;
  r.rho_min = pr.phi - std::atan(pr.kh);  // P > 0 above it
  // The steepest admissible plane: it must pass on the soil side of every vertex of the back
  // (x <= x_vertex at the vertex's height), and the force triangle must stay closed,
  // rho - phi - delta + omega < pi/2.
  r.rho_max = kPi / 2;
  for (std::size_t i = 1; i < pr.back.size(); ++i) {
    const Point2& v = pr.back[i];
    if (v.y > heel.y && v.x < heel.x) r.rho_max = std::min(r.rho_max, std::atan2(v.y - heel.y, heel.x - v.x));
  }
  require(r.rho_max + pr.omega - pr.phi - pr.delta < kPi / 2,
          "the force triangle does not close below rho_max (omega too large for phi + delta)");
  require(r.rho_max > r.rho_min, "no admissible slip plane: the back leans over the soil at or beyond phi");

  // Coarse scan for a bracket (GSL's minimisers need f(guess) below both ends). Not
  // gsl_min_find_bracket: it is undocumented and expands its interval by golden steps past
  // (phi, rho_max), where the wedge does not exist (negative thrust, a plane through the wall).
  double best = -1, best_rho = r.rho_max;
  int best_i = kScan;
  for (int i = 1; i <= kScan; ++i) {
    const double rho = r.rho_min + (r.rho_max - r.rho_min) * i / kScan;
    const double p = wedge_thrust(pr, rho);
    if (p > best) {
      best = p;
      best_rho = rho;
      best_i = i;
    }
  }
  if (best_i == kScan) {
    // The thrust still grows where the plane touches the back: the maximum is on the boundary.
    r.interior = false;
    r.rho = r.rho_max;
    r.thrust = wedge_thrust(pr, r.rho, &r.weight);
    return r;
  }
  const double step = (r.rho_max - r.rho_min) / kScan;
  double lo = best_rho - step, hi = best_rho + step;

  GslFunction params{&pr};
  gsl_function f{&negative_thrust, &params};
  std::unique_ptr<gsl_min_fminimizer, decltype(&gsl_min_fminimizer_free)> s(
      gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent), &gsl_min_fminimizer_free);
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  int status = gsl_min_fminimizer_set(s.get(), &f, best_rho, lo, hi);
  double rho = best_rho;
  int it = 0;
  while (status == GSL_SUCCESS && it < kMaxIterations) {
    ++it;
    status = gsl_min_fminimizer_iterate(s.get());
    if (status != GSL_SUCCESS) break;
    rho = gsl_min_fminimizer_x_minimum(s.get());
    lo = gsl_min_fminimizer_x_lower(s.get());
    hi = gsl_min_fminimizer_x_upper(s.get());
    if (gsl_min_test_interval(lo, hi, kRhoTol, 0.0) == GSL_SUCCESS) break;
  }
  gsl_set_error_handler(old);
  require(status == GSL_SUCCESS, std::string("gsl_min_fminimizer_brent failed: ") + gsl_strerror(status));
  r.rho = rho;
  r.iterations = it;
  r.thrust = wedge_thrust(pr, rho, &r.weight);
  return r;
}

const char* to_string(Idealisation i) {
  switch (i) {
    case Idealisation::battered_back: return "battered_back";
    case Idealisation::vertical_back_phi: return "vertical_back_phi";
    case Idealisation::stepped_face: return "stepped_face";
    case Idealisation::rankine_back: return "rankine_back";
  }
  return "?";
}

double wall_friction_angle(const SegmentalWall& w) { return std::min(std::atan(w.mu_block_soil), w.phi); }

WedgeProblem wall_wedge(const SegmentalWall& w, Idealisation idl, int j) {
  check_wall(w);
  require(j >= 0 && j < w.courses, "interface " + std::to_string(j) + " outside 0.." + std::to_string(w.courses - 1));
  const int n = w.courses;
  const double h = w.block_height, H = n * h;
  WedgeProblem p;
  p.phi = w.phi;
  p.unit_weight = w.soil_unit_weight;
  p.kh = w.kh;
  switch (idl) {
    case Idealisation::battered_back:
      // The line through the heels (inner bottom corners) x = heel_x - setback y / h, from heel j
      // to the surface; it touches every heel and leaves the blocks on its +x side.
      p.back = {{course_face_x(w, j), j * h}, {w.heel_x - w.setback * H / h, H}};
      p.omega = std::atan(w.setback / h);
      p.delta = wall_friction_angle(w);
      break;
    case Idealisation::vertical_back_phi:
    case Idealisation::rankine_back: {
      // Vertical plane through the heel of the top course, the innermost point of the wall: a
      // vertical through a lower heel would cut the courses above it (the wall leans into the soil).
      const double xv = course_face_x(w, n - 1);
      p.back = {{xv, j * h}, {xv, H}};
      p.omega = 0;
      p.delta = idl == Idealisation::vertical_back_phi ? w.phi : 0.0;
      break;
    }
    case Idealisation::stepped_face:
      // Up the face of course j, along the underside of each set-back, up the face of the next
      // (README eq. LE-7 is this polygon's area while the plane passes under every heel).
      p.back = {{course_face_x(w, j), j * h}};
      for (int k = j + 1; k < n; ++k) {
        p.back.push_back({course_face_x(w, k - 1), k * h});
        p.back.push_back({course_face_x(w, k), k * h});
      }
      p.back.push_back({course_face_x(w, n - 1), H});
      p.omega = 0;
      p.delta = wall_friction_angle(w);
      break;
  }
  return p;
}

double caught_soil_weight(const SegmentalWall& w, int j) {
  // Course k's strip between x_v = face(n-1) and face(k): width setback (n - 1 - k), height h
  // (README eq. LE-8).
  double area = 0;
  for (int k = j; k < w.courses; ++k) area += w.setback * (w.courses - 1 - k) * w.block_height;
  return w.soil_unit_weight * area;
}

WallResult analyse_wall(const SegmentalWall& w, Idealisation idl) {
  check_wall(w);
  const int n = w.courses;
  const double h = w.block_height, H = n * h;
  const bool soil_with_wall = idl == Idealisation::vertical_back_phi || idl == Idealisation::rankine_back;
  WallResult res;
  res.idealisation = idl;
  res.courses = n;

  // Thrust on the back above every heel level m (P[n] = 0): the part above interface j carries
  // P[j], and P[m] - P[m+1] acts in the band of course m (for the moment about the toe).
  std::vector<double> P(n + 1, 0.0);
  std::vector<WedgeResult> wedges(n);
  WedgeProblem prob0 = wall_wedge(w, idl, 0);
  res.delta = prob0.delta;
  for (int m = 0; m < n; ++m) {
    wedges[m] = trial_wedge(wall_wedge(w, idl, m));
    P[m] = wedges[m].thrust;
  }
  // Unit force on the wall (README eq. LE-4): outward +x, upward +y.
  const double ex = std::cos(prob0.omega - prob0.delta), ey = std::sin(prob0.omega - prob0.delta);
  const double xv = course_face_x(w, n - 1);
  const double block_w = w.block_unit_weight * w.block_width * h;

  res.fs_sliding = std::numeric_limits<double>::infinity();
  res.fs_overturning = std::numeric_limits<double>::infinity();
  for (int j = 0; j < n; ++j) {
    InterfaceCheck c;
    c.interface = j;
    c.retained_height = H - j * h;
    c.thrust = P[j];
    c.slip_angle = wedges[j].rho;
    c.wedge_interior = wedges[j].interior;
    c.force_out = P[j] * ex;
    c.force_down = 0.0 - P[j] * ey;  // 0 - x: no -0 in the table when ey = 0
    c.block_weight = block_w * (n - j);
    c.soil_weight = soil_with_wall ? caught_soil_weight(w, j) : 0.0;
    c.mu = j == 0 ? w.mu_block_base : w.mu_block_block;
    // README eq. LE-5.
    const double normal = c.block_weight + c.soil_weight + c.force_down;
    // The inertial force of the part (blocks and the soil moving with them) outward (eq. LE-10).
    const double out = c.force_out + w.kh * (c.block_weight + c.soil_weight);
    c.fs_sliding = normal > 0 ? c.mu * normal / out : 0.0;

    // Moments about the toe (outer bottom corner of course j), README eq. LE-6: M = (x - x_t) F_y
    // - (y - y_t) F_x per component; > 0 turns the part into the soil (resisting), < 0 out of it.
    const double xt = course_face_x(w, j) + w.block_width, yt = j * h;
    double mr = 0, mo = 0;
    auto add = [&](double m) { (m >= 0 ? mr : mo) += std::abs(m); };
    for (int k = j; k < n; ++k) {
      const double yk = (k + 0.5) * h - yt;  // the course's centroid above the toe
      add((course_face_x(w, k) + w.block_width / 2 - xt) * (-block_w));
      add(-yk * w.kh * block_w);
      if (soil_with_wall) {
        const double ws = w.soil_unit_weight * w.setback * (n - 1 - k) * h;
        add(((xv + course_face_x(w, k)) / 2 - xt) * (-ws));
        add(-yk * w.kh * ws);
      }
      // Thrust increment in course k's band, at the centroid of a pressure linear in the depth z:
      // z_c = 2/3 (z1^3 - z2^3)/(z1^2 - z2^2), z1, z2 the depths of the band's bottom and top
      // (exact for a straight back, where P ~ z^2; README for the stepped face).
      const double dP = P[k] - P[k + 1];
      const double z1 = H - k * h, z2 = H - (k + 1) * h;
      const double yc = H - 2.0 / 3.0 * (z1 * z1 * z1 - z2 * z2 * z2) / (z1 * z1 - z2 * z2);
      double xp = 0;
      switch (idl) {
        case Idealisation::battered_back: xp = w.heel_x - w.setback * yc / h; break;
        case Idealisation::vertical_back_phi:
        case Idealisation::rankine_back: xp = xv; break;
        case Idealisation::stepped_face: xp = course_face_x(w, k); break;
      }
      add(-(yc - yt) * dP * ex);
      add((xp - xt) * dP * ey);
    }
    c.moment_resisting = mr;
    c.moment_overturning = mo;
    c.fs_overturning = mo > 0 ? mr / mo : std::numeric_limits<double>::infinity();
    if (c.fs_sliding < res.fs_sliding) {
      res.fs_sliding = c.fs_sliding;
      res.sliding_interface = j;
    }
    if (c.fs_overturning < res.fs_overturning) {
      res.fs_overturning = c.fs_overturning;
      res.overturning_interface = j;
    }
    res.interfaces.push_back(c);
  }
  return res;
}

nlohmann::json wall_result_json(const WallResult& r) {
  nlohmann::json ifs = nlohmann::json::array();
  for (const InterfaceCheck& c : r.interfaces)
    ifs.push_back({{"interface", c.interface},
                   {"retained_height_m", c.retained_height},
                   {"thrust_N_per_m", c.thrust},
                   {"slip_angle_deg", c.slip_angle * 180 / kPi},
                   {"wedge_interior", c.wedge_interior},
                   {"force_out_N_per_m", c.force_out},
                   {"force_down_N_per_m", c.force_down},
                   {"block_weight_N_per_m", c.block_weight},
                   {"soil_weight_N_per_m", c.soil_weight},
                   {"mu", c.mu},
                   {"fs_sliding", c.fs_sliding},
                   {"moment_resisting_Nm_per_m", c.moment_resisting},
                   {"moment_overturning_Nm_per_m", c.moment_overturning},
                   {"fs_overturning", c.fs_overturning}});
  return {{"idealisation", to_string(r.idealisation)},
          {"courses", r.courses},
          {"delta_deg", r.delta * 180 / kPi},
          {"fs_sliding", r.fs_sliding},
          {"sliding_interface", r.sliding_interface},
          {"fs_overturning", r.fs_overturning},
          {"overturning_interface", r.overturning_interface},
          {"interfaces", ifs}};
}

double critical_courses(SegmentalWall w, Idealisation i, int max_courses) {
  for (int n = 1; n <= max_courses; ++n) {
    w.courses = n;
    if (analyse_wall(w, i).fs_sliding < 1) return n;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

double critical_kh(SegmentalWall w, Idealisation idl) {
  auto fs = [&](double kh) {
    w.kh = kh;
    return analyse_wall(w, idl).fs_sliding;
  };
  if (fs(0) < 1) return 0;
  double lo = 0, hi = std::tan(w.phi) * (1 - 1e-9);
  if (fs(hi) >= 1) return NAN;
  while (hi - lo > 1e-6) {
    const double mid = 0.5 * (lo + hi);
    (fs(mid) >= 1 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace sph::analysis
