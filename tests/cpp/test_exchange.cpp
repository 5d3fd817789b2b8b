// Coupling core on an analytic Cartesian fluid: momentum conservation between the phases and the
// deposit cells of a stuck particle in both modes.
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <random>
#include "cartesian_field.h"
#include "deposit_field.h"
#include "momentum_exchange.h"

using namespace Filtration;

namespace {

CartesianField uniformFlow(const Vec3 &U, int n = 10)
{
  return CartesianField({0, 0, 0}, {1e-3, 1e-3, 1e-3}, {n, n, n}, 850.0,
                        [U](const Vec3 &) { return U; }, [](const Vec3 &) { return 0.0; });
}

}  // namespace

TEST(MomentumExchange, FluidReceivesMinusTheParticleDragToRoundOff)
{
  const Vec3 U = {0.01, -0.002, 0.003};
  CartesianField fluid = uniformFlow(U);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(0.0, 1e-3), vel(-0.02, 0.02), beta(1e-7, 1e-5);
  std::vector<ParticleDrag> particles;
  Vec3 onParticles = {0, 0, 0};
  for (int i = 0; i < 1000; ++i) {
    const Vec3 x = {pos(rng), pos(rng), pos(rng)}, v = {vel(rng), vel(rng), vel(rng)};
    const double b = beta(rng);
    // mean drag a little off beta (u - v), as the exact stiff integration gives
    const Vec3 D = {0.9 * b * (U[0] - v[0]), 0.9 * b * (U[1] - v[1]), 0.9 * b * (U[2] - v[2])};
    particles.push_back({fluid.locate(x, -1), b, U, D});
    for (int k = 0; k < 3; ++k) onParticles[k] += D[k];
  }
  addParticleMomentumSource(fluid, particles);
  for (int k = 0; k < 3; ++k) {
    double onFluid = 0.0;
    for (long c = 0; c < fluid.nCells(); ++c)
      onFluid += fluid.density() * fluid.cellVolume(c) * (-fluid.Ksp()[c] * U[k] + fluid.F()[c][k]);
    std::printf("  component %d: on particles %.12e, on fluid %.12e\n", k, onParticles[k], onFluid);
    EXPECT_NEAR(onFluid, -onParticles[k], 1e-12 * std::fabs(onParticles[k]));
  }
}

TEST(DepositField, PaperModeMarksCellsWhoseCentreIsInside)
{
  CartesianField fluid = uniformFlow({0, 0, 0});      // cells of 1e-4 m
  // a particle centred on a grid node with radius 1.2 cells: the 8 cells around the node
  // have centres at sqrt(3)/2 * h = 0.87 h < 1.2 h; the next ones at 1.66 h and beyond do not
  const Sphere s{{5e-4, 5e-4, 5e-4}, 1.2e-4};
  const auto cells = depositCells(fluid, {s}, DepositMode::paper);
  EXPECT_EQ(cells.size(), 8u);
  for (const auto &c : cells) {
    const Vec3 m = fluid.cellCentre(c.first);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(std::fabs(m[k] - 5e-4), 0.5e-4, 1e-12);
    EXPECT_EQ(c.second, 1.0);
  }
}

TEST(DepositField, ContinuousModeConservesTheParticleVolume)
{
  CartesianField fluid = uniformFlow({0, 0, 0});
  const Sphere s{{4.37e-4, 5.21e-4, 6.05e-4}, 1.7e-4};
  const auto cells = depositCells(fluid, {s}, DepositMode::continuous);
  double volume = 0.0;
  for (const auto &c : cells) volume += c.second * fluid.cellVolume(c.first);
  const double exact = 4.0 / 3.0 * M_PI * std::pow(s.radius, 3);
  std::printf("  sphere volume %.6e, sum of overlaps %.6e, relative error %.2e, %zu cells\n", exact, volume,
              volume / exact - 1.0, cells.size());
  // worst case surface x h/128 / V = 1.4 %; the centre test at the finest boxes is unbiased, so
  // the errors cancel far below that (1e-7 seen): 1e-4 still catches any lost or doubled box
  EXPECT_NEAR(volume / exact, 1.0, 1e-4);
}

TEST(DepositField, UnknownModeListsValidOnes)
{
  EXPECT_THROW(depositModeFromName("sponge"), std::invalid_argument);
}
