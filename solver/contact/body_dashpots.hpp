#pragma once
// The dashpots of a contact between two rigid bodies (block-block, block-wall).
//
// Eqs 22 and 26 size a pair's dashpot as c = 2 zeta sqrt(m* k) with the pair's effective mass.
// A boundary particle of a rigid body cannot move on its own, so its share of the body's mass
// (M / particle count) is no mass any mode of the bodies has. With it, a block resting on n of its
// N boundary particles bounces with a damping ratio zeta sqrt(n / N), not zeta; and when a column
// of blocks rocks and lands on an edge, the few particles that land carry dashpots sized for their
// own tiny mass, so the landing is nearly elastic.
//
// Here the contact between bodies A and B, made of springs k_i (i over its active particle pairs,
// K = sum k_i), gets the dashpot of one contact of stiffness K between the bodies' reduced mass
// M* = M_A M_B / (M_A + M_B) (M_A when B is kinematic): C = 2 zeta sqrt(M* K), shared among the
// springs in proportion to their stiffness. Spring i then acts on the mass
//     m_i = M* k_i / K,   so that  sum_i 2 zeta sqrt(m_i k_i) = 2 zeta sqrt(M* K).
// Normal and tangential springs share alike: both stiffnesses go as sqrt(delta / h*) for one pair
// of bodies (eqs 20, 24), so the normal shares serve both. The bounce of a body on its contact
// then has the damping ratio set (Cundall & Strack 1979 define the contact's damping with the two
// bodies' masses; so does the relation between damping ratio and restitution of Tsuji et al. 1992).
#include "body/rigid_body.hpp"

#include <cstddef>
#include <vector>

namespace sph {

class BodyDashpots {
 public:
  // Starts a force pass: every body pair's stiffness sum to zero.
  void reset(const std::vector<RigidBody>& bodies);
  // Spring of normal and tangential stiffness kn, ks (weighted by its pass weight) between a and b.
  void add(std::size_t a, std::size_t b, double kn, double ks) {
    sum_[index(a, b)] += kn;
    shear_sum_[index(a, b)] += ks;
  }
  // The mass the dashpots of a spring of (unweighted) stiffness k between a and b act on, after
  // every add: M* k / K. A spring whose force counts with weight w then damps w 2 zeta sqrt(M*/K) k.
  double mass(std::size_t a, std::size_t b, double k) const;
  // The highest frequency of any contact of the pass, sqrt(K / M*) over normal and tangential
  // stiffness sums (rad/s): the contact's dashpots are stiffness-proportional, c = (2 zeta / this) k,
  // so it bounds how weakly a slow mode of the bodies is damped (verification/block_stack README).
  double highest_frequency() const;

 private:
  std::size_t index(std::size_t a, std::size_t b) const { return a < b ? a * n_ + b : b * n_ + a; }
  std::size_t n_ = 0;
  std::vector<double> sum_, shear_sum_, reduced_;  // per pair: K_n, K_s, M*
};

}  // namespace sph
