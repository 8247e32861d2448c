#pragma once
// Effects `contact.soil_block`, `contact.block_block`, `contact.block_wall` with
// [contact] model = "surface": each particle of one side, a disc of radius half its spacing,
// meets the outline of the other body rather than that body's particles. The overlap is the disc's
// radius less its signed distance to the outline (contact/contact_law.hpp: surface_law), the
// normal is the outline's (a vertex's normal where the nearest feature is a corner), and the law
// is the particle model's (eqs 19-27: Hertz-type normal force, dashpot, tangential spring with
// history, rotation and reset to the Coulomb cap, friction per pair of materials). A flat face is
// flat: the rows of particles that make the paper's model a washboard meet a straight edge.
//
// Which particles meet which outline:
//   soil_block   every soil particle near a block meets the block's outline;
//   two polygons both ways, each with weight 1/2 (a two-pass node-to-segment contact, as in
//                finite-element contact: a corner of either body on a face of the other is caught
//                by its own particle, and a face on a face counts once);
//   a disc       its one particle meets the polygon's outline (weight 1); two discs meet as in the
//                particle model (their outlines are circles: the same overlap and law).
// The force acts at the contact point on the outline, on both bodies, so a friction force carries
// no spurious moment between them. Candidates (a particle and a body) come from the shared
// neighbour list, whose radius covers the disc's radius plus the largest gap between the outline
// and the body's own particles (body/geometry.hpp: outline_cover); they are kept with the list
// and carry their tangential springs. That radius is the soil kernel's and the list's skin, far
// beyond a contact's reach, so most candidates are apart: a particle beyond the reach of the
// outline's bounding box skips the nearest-point query (body/geometry.hpp: out_of_reach, exact).
#include "contact/body_dashpots.hpp"
#include "contact/contact_setup.hpp"
#include "body/geometry.hpp"
#include "state/effect.hpp"

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace sph {

class SurfaceContact : public Effect {
 public:
  SurfaceContact(const Scene& scene, ContactKind kind);
  std::string name() const override { return setup_.name(); }
  void initialise(State& s) override;
  void soil_removed(State& s, const std::vector<std::size_t>& new_index, std::size_t old_count) override;
  void forces(State& s) override;
  double interaction_radius(const State& s) const override;
  double stable_dt(const State& s) const override;
  double potential_energy(const State&) const override { return energy_; }
  bool fast() const override { return setup_.kind != ContactKind::soil_block; }
  void save(std::ostream& o) const override;
  void restore(std::istream& i) override;

  std::size_t active_pairs() const { return active_; }
  double max_overlap() const { return max_overlap_; }
  // Between bodies: the highest contact frequency of the last step (contact/body_dashpots.hpp).
  double contact_frequency() const { return dashpots_.highest_frequency(); }

 private:
  struct Candidate {
    std::uint32_t particle;  // soil index (soil_block) or boundary particle index
    std::uint32_t body;      // the body whose outline the particle meets
    double weight;           // 1/2 between two polygons (both passes), else 1
    PairLaw law;
    ContactParameters parameters;
    Vec2 shear;          // eq. 25
  };
  std::uint64_t key(std::size_t particle, std::size_t body) const {
    return (static_cast<std::uint64_t>(particle) << 32) | body;
  }
  // The weight of body a's particles against body b's outline; 0 when that pass does not run.
  double pass_weight(const RigidBody& a, std::size_t ia, const RigidBody& b, std::size_t ib) const;
  void rebuild(const State& s);

  ContactSetup setup_;
  std::vector<double> cover_;    // per body: outline_cover of its particles
  std::vector<OutlineBox> box_;  // per body: its outline's box (body frame), to skip candidates out of reach
  std::vector<PairLaw> laws_;    // every kind of pair that can occur (stable step, search radius)
  double radius_ = 0;
  std::vector<Candidate> candidates_;
  struct Touch {  // one candidate's geometry in the current step
    double delta = 0;
    Vec2 normal, point, vrel;  // toward the particle; where the forces act; v_particle - v_body there
  };
  std::vector<Touch> touches_;
  BodyDashpots dashpots_;
  std::vector<std::pair<double, double>> rotation_;  // cos, sin of each body's angle
  Springs shear_;  // springs between a rebuild and the next / a restore
  std::uint64_t generation_ = 0;
  bool built_ = false;
  double energy_ = 0, max_overlap_ = 0;
  std::size_t active_ = 0;
};

}  // namespace sph
