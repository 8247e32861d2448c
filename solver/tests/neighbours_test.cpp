#include "core/error.hpp"
#include "neighbours/cell_list.hpp"
#include "neighbours/verlet_skin.hpp"
#include "state/state.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

using sph::NeighbourList;

static std::set<std::uint32_t> brute(const std::vector<Eigen::Vector2d>& p, std::size_t i, double rc) {
  std::set<std::uint32_t> out;
  for (std::size_t j = 0; j < p.size(); ++j)
    if (j != i && (p[i] - p[j]).squaredNorm() < rc * rc) out.insert(static_cast<std::uint32_t>(j));
  return out;
}

TEST(Neighbours, MatchBruteForceOnRandomParticles) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 2.0);
  std::vector<Eigen::Vector2d> p(1500);
  for (auto& x : p) x = {u(rng), u(rng)};
  const double rc = 0.11;
  // Points exactly on cell edges and at distance exactly rc (excluded: r < rc is the rule).
  p.push_back({-1.0 + 3 * rc, 0.5});
  p.push_back({-1.0 + 3 * rc, 0.5 + rc});
  p.push_back({-1.0 + 4 * rc, 0.5});
  NeighbourList nl;
  const std::size_t nq = p.size() - 50;  // the last 50 are neighbours only (like ghosts)
  nl.build(p, nq, rc);
  ASSERT_EQ(nl.size(), nq);
  for (std::size_t i = 0; i < nq; ++i) {
    const std::set<std::uint32_t> got(nl.begin(i), nl.end(i));
    EXPECT_EQ(got.size(), static_cast<std::size_t>(nl.end(i) - nl.begin(i))) << "duplicates for " << i;
    EXPECT_EQ(got, brute(p, i, rc)) << "particle " << i;
  }
}

TEST(Neighbours, LatticeOnCellEdges) {
  // A lattice with spacing equal to the cutoff / 2 puts many points exactly on cell boundaries.
  std::vector<Eigen::Vector2d> p;
  const double dx = 0.05, rc = 0.1;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) p.push_back({i * dx, j * dx});
  NeighbourList nl;
  nl.build(p, p.size(), rc * 1.0000001);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::set<std::uint32_t> got(nl.begin(i), nl.end(i));
    EXPECT_EQ(got, brute(p, i, rc * 1.0000001));
  }
}

// --- Verlet skin --------------------------------------------------------------------------------
TEST(VerletSkin, StaleExactlyWhenTwoPointsMayHaveClosedTheSkin) {
  using V = std::vector<Eigen::Vector2d>;
  sph::VerletSkin skin(0.1);
  V a{{0, 0}, {1, 0}}, none;
  const double cutoff = 1.0;
  EXPECT_TRUE(skin.stale(a, none, cutoff, 0.0)) << "never built";
  const double s = skin.skin_for(cutoff, 0.0);
  EXPECT_DOUBLE_EQ(s, 0.1);
  skin.built(a, none, cutoff, s);
  EXPECT_FALSE(skin.stale(a, none, cutoff, 0.0));
  V moved = a;
  moved[1].x() -= 0.049;  // 2 * 0.049 < 0.1: no pair can have come from beyond cutoff + skin
  EXPECT_FALSE(skin.stale(moved, none, cutoff, 0.0));
  moved[1].x() -= 0.002;  // 2 * 0.051 >= 0.1
  EXPECT_TRUE(skin.stale(moved, none, cutoff, 0.0));
  // Travel still to come (bodies' sub-steps) counts as displacement.
  EXPECT_TRUE(skin.stale(a, none, cutoff, 0.05));
  EXPECT_TRUE(skin.stale(a, none, 1.5 * cutoff, 0.0)) << "a larger cutoff needs a new list";
  EXPECT_TRUE(skin.stale(V{{0, 0}}, none, cutoff, 0.0)) << "a point set of another size";
  // The second set (rigid-body particles) is tracked after the first.
  V b{{5, 5}};
  skin.built(a, b, cutoff, s);
  b[0].y() += 0.06;
  EXPECT_TRUE(skin.stale(a, b, cutoff, 0.0));
}

TEST(VerletSkin, ZeroFractionRebuildsEveryStepWithTheBodiesTravelAsPadding) {
  sph::VerletSkin skin(0.0);
  std::vector<Eigen::Vector2d> a{{0, 0}}, none;
  EXPECT_DOUBLE_EQ(skin.skin_for(1.0, 0.01), 0.02);
  skin.built(a, none, 1.0, 0.02);
  EXPECT_TRUE(skin.stale(a, none, 1.0, 0.0));
}

// --- Kernel pairs ------------------------------------------------------------------------------
// The pairs kept from a skin-padded list are exactly the SPH pairs inside the support, also after
// the points moved (less than half the skin) without a rebuild, with dW/dr / r of the kernel.
TEST(KernelPairs, AreTheSupportPairsOfASkinPaddedListAfterMotion) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0), d(-1.0, 1.0);
  sph::State st;
  const std::size_t n = 800;
  st.soil.resize(n);
  for (auto& x : st.soil.x) x = {u(rng), u(rng)};
  st.ghosts.x = {{-0.01, 0.5}, {0.5, -0.02}};  // images take part as neighbours, not as query points
  st.kernel.emplace(0.02);
  const double support = st.kernel->support(), skin = 0.1 * support;
  st.build_neighbours(support + skin);
  for (auto& x : st.soil.x) x += Eigen::Vector2d(d(rng), d(rng)).normalized() * (0.49 * skin / 2);
  st.refresh_kernel_pairs();
  std::vector<Eigen::Vector2d> all = st.soil.x;
  all.insert(all.end(), st.ghosts.x.begin(), st.ghosts.x.end());
  std::size_t total = 0;
  for (std::size_t a = 0; a < n; ++a) {
    std::set<std::uint32_t> got;
    for (std::uint32_t k = st.pairs.first[a]; k < st.pairs.last[a]; ++k) {
      const std::uint32_t b = st.pairs.j[k];
      got.insert(b);
      const double r = (st.soil.x[a] - all[b]).norm();
      EXPECT_EQ(st.pairs.dw_over_r[k], st.kernel->dW_over_r(r));  // to the bit: the same r, the same operations
    }
    EXPECT_EQ(got, brute(all, a, support)) << "particle " << a;
    total += got.size();
  }
  EXPECT_EQ(st.pairs.size(), total);
  EXPECT_GT(total, n) << "the test must exercise pairs";
}

// The fuzzer's find: a particle and its mirror image on one vertical line 1e12 m apart span no
// area, so the old guard (extent x times extent y) let the grid of 4e11 cells be allocated.
TEST(Neighbours, PointsOnOneLineFarApartStopTheRunInsteadOfAllocating) {
  const std::vector<Eigen::Vector2d> p{{0.0, 1e12}, {0.0, -1e12}};
  NeighbourList nl;
  EXPECT_THROW(nl.build(p, 2, 2.7), sph::RunAborted);
}
