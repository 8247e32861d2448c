#pragma once
// Effects `contact.soil_block`, `contact.block_block`, `contact.block_wall` ([contact]): the soft
// contact law (contact/contact_law.hpp) over the shared neighbour list. Each pair is visited once,
// from the boundary particle's list: soil_block takes its soil neighbours (a soil particle against
// a block, held or free: soil meets fixed walls and bases through the mirror walls of
// boundary.walls, which a second, contact, support would double); block_block its boundary neighbours j > i of another non-wall body;
// block_wall its boundary neighbours j > i where exactly one of the two bodies is a wall. Forces
// go to the body through RigidBodies::add_force (eqs 16-17) and to a soil particle as the external
// acceleration f / m of eq. 2. The tangential spring of each pair lives in a map keyed by the pair
// and is dropped as soon as the pair separates.
//
// The fast kinds (block_block, block_wall) run every body sub-step: they keep the boundary pairs
// of the current neighbour list that can touch (different bodies of the wanted class) in a compact
// candidate list, rebuilt when the list is, which carries each pair's tangential spring.
//
// Stable step: dt <= dt_factor * sqrt(m* / k) for every class of pair that can occur, with
// k = max(k_n, k_s) at the overlap max(largest overlap seen last step, reference_overlap * h*),
// so the limit follows the stiffness actually reached (the Hertz tangent grows as sqrt(delta)).
#include "contact/body_dashpots.hpp"
#include "contact/contact_setup.hpp"
#include "state/effect.hpp"
#include "scene/scene.hpp"

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace sph {

class ParticleContact : public Effect {
 public:
  using Kind = ContactKind;
  ParticleContact(const Scene& scene, Kind kind);
  std::string name() const override { return setup_.name(); }
  void initialise(State& s) override;
  void soil_removed(State& s, const std::vector<std::size_t>& new_index, std::size_t old_count) override;
  void forces(State& s) override;
  double interaction_radius(const State& s) const override;
  double stable_dt(const State& s) const override;
  double potential_energy(const State&) const override { return energy_; }
  // Block-block and block-wall contacts (aluminium on aluminium) are sub-cycled with the bodies.
  bool fast() const override { return setup_.kind != Kind::soil_block; }
  void save(std::ostream& o) const override;   // the tangential springs and the overlap the step saw
  void restore(std::istream& i) override;

  std::size_t active_pairs() const { return active_; }
  double max_overlap() const { return max_overlap_; }
  // Between bodies: the highest contact frequency of the last step (contact/body_dashpots.hpp).
  double contact_frequency() const { return dashpots_.highest_frequency(); }
  std::size_t sliding_pairs() const { return sliding_; }

 private:
  void soil_forces(State& s);
  void body_pair_forces(State& s);
  void rebuild_candidates(const State& s);
  std::uint64_t key(std::size_t a, std::size_t b) const { return (static_cast<std::uint64_t>(a) << 32) | b; }

  ContactSetup setup_;
  std::vector<std::pair<ContactSide, ContactSide>> classes_;  // one per kind of pair that can occur
  Springs shear_;             // eq. 25 per pair (soil pairs; saved state)
  struct Candidate {
    std::uint32_t a, b;  // boundary particle indices: a the other body's, b the block's
    Vec2 shear;          // eq. 25
    PairLaw law;         // constant for the pair: set when the list is rebuilt
    ContactParameters parameters;
  };
  std::vector<Candidate> candidates_;
  std::vector<double> overlap_;  // per candidate, this step
  BodyDashpots dashpots_;
  static std::size_t body(const State& s, std::size_t particle) {
    return static_cast<std::size_t>(s.rigid.particles.body[particle]);
  }
  std::uint64_t generation_ = 0;
  double energy_ = 0, max_overlap_ = 0;
  std::size_t active_ = 0, sliding_ = 0;
};

}  // namespace sph
