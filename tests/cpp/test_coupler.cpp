// Coupler on LIGGGHTS (DemHost) and an analytic uniform flow (CartesianField): particles outside
// the fluid are removed and counted, particles relax to the flow with stiff drag, and the fluid
// receives exactly minus the momentum the particles gained.
#include <gtest/gtest.h>
#include <mpi.h>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include "cartesian_field.h"
#include "coupler.h"
#include "dem_host.h"
#include "dem_test_support.h"

using namespace Filtration;

TEST(Coupler, UniformFlowRelaxationConservationAndRemoval)
{
  const double mu = 0.05, rho_f = 850.0, rho_p = 2500.0, d = 1e-5;
  const double tau = rho_p * d * d / (18 * mu), dt = 10 * tau;
  const Vec3 U = {0.01, -0.004, 0.002};
  DemHost dem(MPI_COMM_WORLD, {"-log", "none", "-screen", "none"});
  FiltrationTest::openDeck(dem, "-1e-3", "2e-3");
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(1e-4, 9e-4);
  for (int i = 0; i < 20; ++i)
    dem.command("create_atoms 1 single " + std::to_string(pos(rng)) + " " + std::to_string(pos(rng)) + " " +
                std::to_string(pos(rng)) + " units box");
  dem.command("create_atoms 1 single 1.5e-3 5e-4 5e-4 units box");          // outside the fluid
  dem.command("set type 1 diameter " + std::to_string(d) + " density " + std::to_string(rho_p));
  FiltrationTest::coupledDrag(dem, mu, rho_f, dt);

  CartesianField fluid({0, 0, 0}, {1e-3, 1e-3, 1e-3}, {8, 8, 8}, rho_f, [U](const Vec3 &) { return U; },
                       [](const Vec3 &) { return 0.0; });
  Coupler coupler(dem, fluid, FiltrationTest::stokesCoupling(mu, 5));

  Vec3 toFluid = {0, 0, 0};
  for (int interval = 0; interval < 4; ++interval) {
    coupler.exchange();
    coupler.advance();
    coupler.feedback();
    for (int k = 0; k < 3; ++k) toFluid[k] += coupler.lastFluidForce()[k] * 5 * dem.timestep();
  }
  EXPECT_EQ(coupler.removedOutside(), 1);
  ASSERT_EQ(dem.nLocal(), 20);
  Vec3 gained = {0, 0, 0};
  double worst = 0.0;
  for (int i = 0; i < dem.nLocal(); ++i) {
    const Vec3 v = dem.velocity(i);
    for (int k = 0; k < 3; ++k) {
      gained[k] += dem.mass(i) * v[k];
      worst = std::max(worst, std::fabs(v[k] - U[k]) / 0.01);
    }
  }
  std::printf("  dt/tau = 10: max |u_p - U|/|U| after 20 steps %.2e\n", worst);
  EXPECT_LT(worst, 1e-12);
  for (int k = 0; k < 3; ++k) {
    std::printf("  momentum %d: particles gained %.12e, fluid received %.12e\n", k, gained[k], toFluid[k]);
    EXPECT_NEAR(toFluid[k], -gained[k], 1e-12 * std::fabs(gained[k]));
  }
  // the fluid's source of the last interval holds exactly that momentum rate
  Vec3 fromCells = {0, 0, 0};
  for (long c = 0; c < fluid.nCells(); ++c)
    for (int k = 0; k < 3; ++k)
      fromCells[k] += rho_f * fluid.cellVolume(c) * (-fluid.Ksp()[c] * U[k] + fluid.F()[c][k]);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(fromCells[k], coupler.lastFluidForce()[k], 1e-12 * std::fabs(gained[k]) / (5 * dt) + 1e-30);
}

// A particle of 4 cells in quiescent fluid with a linear pressure field: auxiliary points give the
// pressure force -V grad p, and the particle settles at the Stokes velocity -V grad p / (3 pi mu d);
// a particle smaller than a cell samples no points and stays at rest.
TEST(Coupler, AuxiliaryPointsPressureForceOnLargeParticles)
{
  const double mu = 0.05, rho_f = 850.0, rho_p = 2500.0, big = 4e-4, small = 5e-5;
  const Vec3 G = {1e4, -5e3, 2e3};                              // Pa/m
  const double dt = 10 * rho_p * big * big / (18 * mu);
  DemHost dem(MPI_COMM_WORLD, {"-log", "none", "-screen", "none"});
  FiltrationTest::openDeck(dem, "-1e-3", "2e-3");
  for (const std::string &line :
       {std::string("create_atoms 1 single 5e-4 5e-4 5e-4 units box"),
        std::string("create_atoms 1 single 2e-4 8e-4 2e-4 units box"),
        "set atom 1 diameter " + std::to_string(big) + " density " + std::to_string(rho_p),
        "set atom 2 diameter " + std::to_string(small) + " density " + std::to_string(rho_p)})
    dem.command(line);
  FiltrationTest::coupledDrag(dem, mu, rho_f, dt);
  CartesianField fluid = FiltrationTest::quiescentLinearPressure({0, 0, 0}, {1e-3, 1e-3, 1e-3}, {10, 10, 10}, rho_f, G);
  Coupler coupler(dem, fluid, FiltrationTest::stokesCoupling(mu, 5));
  for (int interval = 0; interval < 4; ++interval) {
    coupler.exchange();
    EXPECT_EQ(coupler.withAuxiliaryPoints(), 1);
    coupler.advance();
    coupler.feedback();
  }
  const double V = M_PI / 6 * big * big * big, beta = 3 * M_PI * mu * big;
  for (int i = 0; i < dem.nLocal(); ++i) {
    const Vec3 v = dem.velocity(i);
    for (int k = 0; k < 3; ++k) {
      const double expected = dem.tag(i) == 1 ? -V * G[k] / beta : 0.0;
      std::printf("  particle %ld v[%d] %.12e expected %.12e\n", dem.tag(i), k, v[k], expected);
      EXPECT_NEAR(v[k], expected, 1e-9 * V * 1e4 / beta);
    }
  }
}
