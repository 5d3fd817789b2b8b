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

namespace {
void relaxConserveAndRemove(bool integrates)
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
  dem.command("create_atoms 1 single 1.5e-3 5e-4 5e-4 units box");  // outside the fluid
  dem.command("set type 1 diameter " + std::to_string(d) + " density " + std::to_string(rho_p));
  FiltrationTest::coupledDrag(dem, mu, rho_f, dt, integrates);

  CartesianField fluid(
      {0, 0, 0}, {1e-3, 1e-3, 1e-3}, {8, 8, 8}, rho_f, [U](const Vec3 &) { return U; },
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
}  // namespace

// nve/sphere integrates, the drag fix adds its force and sums the impulse
TEST(Coupler, UniformFlowRelaxationConservationAndRemoval) { relaxConserveAndRemove(false); }

// the drag fix integrates (integrate yes, every scene deck): its impulse balance
TEST(Coupler, UniformFlowRelaxationConservationAndRemovalIntegrated) { relaxConserveAndRemove(true); }

// The momentum sources the drag fix sums per cell in its last half kick (core/folded_sources.h)
// against the coupler's own pass over the particles (fix_modify drag kernel general: no fold), in
// a shear flow with two particle sizes still relaxing (dt = tau/2) and a particle created after an
// exchange (never sampled: left to the coupler's pass). The velocities are the
// same to the bit; the impulses differ by the balance's rounding, 1e-12 of m v (test_dem_host),
// so F by 1e-12 of m v / T per particle, below 1e-12 of Ksp |u| in a cell.
TEST(Coupler, SourcesFoldedIntoTheLastHalfKickEqualTheCouplersPass)
{
  const double mu = 0.05, rho_f = 850.0, rho_p = 2500.0, d = 1e-5;
  const double tau = rho_p * d * d / (18 * mu), dt = 0.5 * tau;
  const double umax = 0.01 + 5.0 * 1e-3;
  auto flow = [](const Vec3 &x) { return Vec3{0.01 + 5.0 * x[1], 0.0, 0.002}; };
  struct Run
  {
    DemHost dem{MPI_COMM_WORLD, {"-log", "none", "-screen", "none"}};
    CartesianField fluid;
    explicit Run(const CartesianField &f) : fluid(f) {}
  };
  const CartesianField grid({0, 0, 0}, {1e-3, 1e-3, 1e-3}, {8, 8, 8}, rho_f, flow, [](const Vec3 &) { return 0.0; });
  Run folded(grid), plain(grid);
  for (Run *r : {&folded, &plain}) {
    FiltrationTest::openDeck(r->dem, "-1e-3", "2e-3");
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> pos(1e-4, 9e-4);
    for (int i = 0; i < 30; ++i)
      r->dem.command("create_atoms 1 single " + std::to_string(pos(rng)) + " " + std::to_string(pos(rng)) + " " +
                     std::to_string(pos(rng)) + " units box");
    r->dem.command("set type 1 diameter " + std::to_string(d) + " density " + std::to_string(rho_p));
    r->dem.command("set atom 5*9 diameter " + std::to_string(1.6 * d));  // heavier: tau 2.6 dt
    FiltrationTest::coupledDrag(r->dem, mu, rho_f, dt, true);
  }
  plain.dem.command("fix_modify drag kernel general");
  Coupler foldedCoupler(folded.dem, folded.fluid, FiltrationTest::stokesCoupling(mu, 5));
  Coupler plainCoupler(plain.dem, plain.fluid, FiltrationTest::stokesCoupling(mu, 5));
  for (int interval = 0; interval < 4; ++interval) {
    for (Coupler *c : {&foldedCoupler, &plainCoupler}) c->exchange();
    if (interval == 2)  // not sampled in this interval: its impulse is dropped, in either pass
      for (Run *r : {&folded, &plain}) r->dem.command("create_atoms 1 single 5e-4 5e-4 5e-4 units box");
    for (Coupler *c : {&foldedCoupler, &plainCoupler}) {
      c->advance();
      c->feedback();
    }
    EXPECT_TRUE(foldedCoupler.sourcesFolded()) << "interval " << interval;
    EXPECT_FALSE(plainCoupler.sourcesFolded());
    double worst = 0.0;
    for (long c = 0; c < grid.nCells(); ++c) {
      const double K = plain.fluid.Ksp()[c];
      EXPECT_NEAR(folded.fluid.Ksp()[c], K, 1e-14 * K) << "cell " << c;
      for (int k = 0; k < 3; ++k) {
        const double F = plain.fluid.F()[c][k], err = std::fabs(folded.fluid.F()[c][k] - F);
        EXPECT_LE(err, 1e-12 * K * umax + 1e-14 * std::fabs(F)) << "cell " << c << " k " << k;
        if (K > 0) worst = std::max(worst, err / (K * umax));
      }
    }
    for (int k = 0; k < 3; ++k) {
      const double D = plainCoupler.lastFluidForce()[k];
      EXPECT_NEAR(foldedCoupler.lastFluidForce()[k], D, 1e-12 * 3 * M_PI * mu * 1.6 * d * umax * 31);
    }
    std::printf("  interval %d: folded sources against the coupler's pass, max |dF| / (Ksp |u|max) %.1e\n", interval,
                worst);
  }
}

// A particle of 4 cells in fluid held at rest by a body force against a linear pressure field:
// auxiliary points give the pressure force -V grad p (paper and undisturbedStress alike), and the
// particle settles at the Stokes velocity -V grad p / (3 pi mu d). A particle smaller than a cell
// samples no points: undisturbedStress gives it the same -V grad p from its centre sample, paper
// nothing (Eq. 22-24 are for auxiliary-point particles).
TEST(Coupler, AuxiliaryPointsPressureForceOnLargeParticles)
{
  for (PressureForce model : {PressureForce::undisturbedStress, PressureForce::paper}) {
    const double mu = 0.05, rho_f = 850.0, rho_p = 2500.0, big = 4e-4, small = 5e-5;
    const Vec3 G = {1e4, -5e3, 2e3};  // Pa/m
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
    CartesianField fluid =
        FiltrationTest::quiescentLinearPressure({0, 0, 0}, {1e-3, 1e-3, 1e-3}, {10, 10, 10}, rho_f, G);
    CouplingSettings settings = FiltrationTest::stokesCoupling(mu, 5);
    settings.pressureForce = model;
    Coupler coupler(dem, fluid, settings);
    Vec3 toFluid = {0, 0, 0};
    for (int interval = 0; interval < 4; ++interval) {
      coupler.exchange();
      EXPECT_EQ(coupler.withAuxiliaryPoints(), 1);
      coupler.advance();
      coupler.feedback();
      for (int k = 0; k < 3; ++k) toFluid[k] += coupler.lastFluidForce()[k] * 5 * dem.timestep();
    }
    // momentum feedback on: what the particles gained from the fluid (drag and pressure force:
    // they started at rest and feel nothing else) the fluid lost
    Vec3 gained = {0, 0, 0};
    for (int i = 0; i < dem.nLocal(); ++i)
      for (int k = 0; k < 3; ++k) gained[k] += dem.mass(i) * dem.velocity(i)[k];
    for (int k = 0; k < 3; ++k) {
      std::printf("  momentum %d: particles gained %.12e, fluid received %.12e\n", k, gained[k], toFluid[k]);
      EXPECT_NEAR(gained[k], -toFluid[k], 1e-12 * std::fabs(gained[0]));
    }
    for (int i = 0; i < dem.nLocal(); ++i) {
      const Vec3 v = dem.velocity(i);
      const double d = 2 * dem.radius(i), V = M_PI / 6 * d * d * d, beta = 3 * M_PI * mu * d;
      const bool pushed = dem.tag(i) == 1 || model == PressureForce::undisturbedStress;
      for (int k = 0; k < 3; ++k) {
        const double expected = pushed ? -V * G[k] / beta : 0.0;
        std::printf("  model %d particle %ld v[%d] %.12e expected %.12e\n", static_cast<int>(model), dem.tag(i), k,
                    v[k], expected);
        // round-off: pressure differences of 2 Pa across the particle on a level of 2e5 Pa
        EXPECT_NEAR(v[k], expected, 1e-10 * std::fabs(V * G[0] / beta));
      }
    }
  }
}

namespace {

// One neutrally buoyant sphere of 4 cells at y = 3e-4 in the plane Poiseuille flow
// u = Uc (1 - ((y - 5e-4)/b)^2) e_x (walls at y = 0 and 1e-3), driven by G_x = mu u'' =
// -2 mu Uc / b^2, either as the pressure itself (inlet-outlet) or as a periodic case's mean
// gradient with a uniform periodic pressure. Returns the particle's velocity along x after 20
// steps of 10 tau (terminal to round-off).
double poiseuilleSphereVelocity(PressureForce model, bool periodic)
{
  const double mu = 0.05, rho_f = 850.0, d = 4e-4, Uc = 1e-3, b = 5e-4;
  const double Gx = -2 * mu * Uc / (b * b);
  const double dt = 10 * rho_f * d * d / (18 * mu);
  DemHost dem(MPI_COMM_WORLD, {"-log", "none", "-screen", "none"});
  FiltrationTest::openDeck(dem, "-1e-3", "3e-3");
  dem.command("create_atoms 1 single 4e-4 3e-4 5e-4 units box");
  dem.command("set atom 1 diameter " + std::to_string(d) + " density " + std::to_string(rho_f));
  FiltrationTest::coupledDrag(dem, mu, rho_f, dt);
  auto u = [=](const Vec3 &x) { return Vec3{Uc * (1 - (x[1] - b) * (x[1] - b) / (b * b)), 0, 0}; };
  auto p = [=](const Vec3 &x) { return periodic ? 3e4 : 3e4 + Gx * x[0]; };
  CartesianField fluid({0, 0, 0}, {2e-3, 1e-3, 1e-3}, {20, 10, 10}, rho_f, u, p, nullptr,
                       periodic ? Vec3{Gx, 0, 0} : Vec3{0, 0, 0});
  CouplingSettings settings = FiltrationTest::stokesCoupling(mu, 5);
  settings.momentumFeedback = false;
  settings.pressureForce = model;
  Coupler coupler(dem, fluid, settings);
  for (int interval = 0; interval < 4; ++interval) {
    coupler.exchange();
    EXPECT_EQ(coupler.withAuxiliaryPoints(), 1);
    coupler.advance();
    coupler.feedback();
  }
  return dem.velocity(0)[0];
}

}  // namespace

// Faxen's law: a free neutrally buoyant sphere in creeping flow moves at u(y_c) + d^2/24 lap u,
// which undisturbedStress gives (its pressure and viscous parts cancel; the analytic flow is
// creeping, so its stress divergence is zero and `none` agrees); paper adds -V G / beta =
// -(d^2/18) lap u, 4/3 of the Faxen slip with the other sign: the sphere overtakes the fluid.
TEST(Coupler, FaxenVelocityOfALargeSphereInPoiseuilleFlow)
{
  const double mu = 0.05, d = 4e-4, Uc = 1e-3, b = 5e-4, y = 3e-4;
  const double lap = -2 * Uc / (b * b), u_c = Uc * (1 - (y - b) * (y - b) / (b * b));
  const double faxen = u_c + d * d / 24 * lap, slip = faxen - u_c;
  const double paper = faxen - M_PI / 6 * d * d * d * (mu * lap) / (3 * M_PI * mu * d);
  for (bool periodic : {false, true}) {
    const double vs = poiseuilleSphereVelocity(PressureForce::undisturbedStress, periodic);
    const double vp = poiseuilleSphereVelocity(PressureForce::paper, periodic);
    const double vn = poiseuilleSphereVelocity(PressureForce::none, periodic);
    std::printf("  %s: u(y_c) %.9e, Faxen %.9e (slip %.3e)\n", periodic ? "periodic, mean gradient" : "pressure field",
                u_c, faxen, slip);
    std::printf("    undisturbedStress %.9e (error %.2e of the slip), paper %.9e (reference %.9e, slip %.2fx "
                "Faxen's), none %.9e\n",
                vs, (vs - faxen) / slip, vp, paper, (vp - u_c) / slip, vn);
    EXPECT_NEAR(vs, faxen, 1e-9 * std::fabs(slip));
    EXPECT_NEAR(vp, paper, 1e-9 * std::fabs(slip));
    EXPECT_NEAR(vn, faxen, 1e-9 * std::fabs(slip));  // creeping flow: none is right as well
  }
}

// A large sphere settling in fluid at rest feels exactly its buoyancy -rho_f V g with every model:
// terminal velocity (rho_p - rho_f) V g / (3 pi mu d).
TEST(Coupler, SettlingLargeSphereFeelsExactlyItsBuoyancy)
{
  const double mu = 0.05, rho_f = 850.0, rho_p = 2500.0, d = 4e-4, g = 9.81;
  const double dt = 10 * rho_p * d * d / (18 * mu);
  const double terminal = -(rho_p - rho_f) * d * d * g / (18 * mu);
  for (PressureForce model : {PressureForce::none, PressureForce::paper, PressureForce::undisturbedStress}) {
    DemHost dem(MPI_COMM_WORLD, {"-log", "none", "-screen", "none"});
    FiltrationTest::openDeck(dem, "-1e-3", "2e-3");
    dem.command("create_atoms 1 single 5e-4 5e-4 6e-4 units box");
    dem.command("set atom 1 diameter " + std::to_string(d) + " density " + std::to_string(rho_p));
    dem.command("fix drag all filtration/drag law stokes mu " + std::to_string(mu) + " rho_f " + std::to_string(rho_f) +
                " flow coupled buoyancy 0 0 -9.81");
    dem.command("fix gravity all gravity 9.81 vector 0 0 -1");
    dem.command("fix integrate all nve/sphere");
    dem.command("timestep " + std::to_string(dt));
    CartesianField fluid(
        {0, 0, 0}, {1e-3, 1e-3, 1e-3}, {10, 10, 10}, rho_f, [](const Vec3 &) { return Vec3{0, 0, 0}; },
        [](const Vec3 &) { return 2e5; });
    CouplingSettings settings = FiltrationTest::stokesCoupling(mu, 5);
    settings.momentumFeedback = false;
    settings.pressureForce = model;
    Coupler coupler(dem, fluid, settings);
    for (int interval = 0; interval < 3; ++interval) {
      coupler.exchange();
      EXPECT_EQ(coupler.withAuxiliaryPoints(), 1);
      coupler.advance();
      coupler.feedback();
    }
    const Vec3 v = dem.velocity(0);
    std::printf("  model %d: v_z %.12e, reference %.12e, error %.2e\n", static_cast<int>(model), v[2], terminal,
                (v[2] - terminal) / terminal);
    EXPECT_NEAR(v[2], terminal, 1e-12 * std::fabs(terminal));
    EXPECT_NEAR(v[0], 0.0, 1e-15);
  }
}
