// The kernel-gradient correction of the velocity gradient ([kernel] velocity_gradient = "corrected",
// soil/continuum.cpp; Bonet & Lok 1999): for a linear velocity field it must return the exact
// gradient at every particle of a free patch, its edges and corners included, to round-off; the
// plain sum gives m1 L inside (the lattice first moment) and misses by tens of percent at the edge,
// which is what makes an uncorrected SPH plate too soft in bending.
#include "core/error.hpp"
#include "prescribed_flow.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace sph {
namespace {

// The largest error of the particles' strain rate and spin against L's, relative to |L|.
double worst_gradient_error(test::PrescribedFlowPatch& patch, const Eigen::Matrix2d& L) {
  patch.prescribe(L, Stress{});
  patch.step(1e-9, false);
  const StrainRate exact{L(0, 0), L(1, 1), 0.5 * (L(0, 1) + L(1, 0)), 0.5 * (L(0, 1) - L(1, 0))};
  double worst = 0;
  for (const StrainRate& d : patch.state().soil.d)
    worst = std::max({worst, std::abs(d.xx - exact.xx), std::abs(d.yy - exact.yy), std::abs(d.xy - exact.xy),
                      std::abs(d.spin - exact.spin)});
  return worst / L.norm();
}

const Eigen::Matrix2d kL = (Eigen::Matrix2d() << 0.3, -1.1, 0.7, -0.4).finished();  // 1/s, no symmetry

TEST(GradientCorrection, CorrectedGradientOfALinearFieldIsExactAtEveryParticle) {
  test::PrescribedFlowPatch patch("soil.elastic", "[kernel]\nvelocity_gradient = \"corrected\"\n", 12);
  const double worst = worst_gradient_error(patch, kL);
  std::printf("corrected: largest |d - exact| / |L| over all %zu particles %.3e\n", patch.state().soil.size(), worst);
  EXPECT_LE(worst, 1e-12);  // round-off of sums of ~30 terms of order |L|
}

TEST(GradientCorrection, PlainGradientMissesAtTheFreeEdge) {
  test::PrescribedFlowPatch patch("soil.elastic", "", 12);
  const double worst = worst_gradient_error(patch, kL);
  std::printf("standard: largest |d - exact| / |L| %.3f (m1 - 1 = %.4f inside)\n", worst, patch.m1() - 1.0);
  EXPECT_GE(worst, 0.2);  // the edge rows see about half a support: far from exact
}

TEST(GradientCorrection, UnknownChoiceIsAnInputError) {
  EXPECT_THROW(parse_scene(test::patch_scene("soil.elastic", "[kernel]\nvelocity_gradient = \"renormalised\"\n"), "p.toml"),
               InputError);
}

}  // namespace
}  // namespace sph
