// DemHost: LIGGGHTS hosted as a library with the plugin loaded, driven by commands.
#include <gtest/gtest.h>
#include <mpi.h>
#include <cmath>
#include <cstdio>
#include <string>
#include "particle_state.h"
#include "dem_host.h"

namespace {

Filtration::DemHost *make_host()
{ return new Filtration::DemHost(MPI_COMM_WORLD, {"-log", "none", "-screen", "none"}); }

// One free particle crossing an empty periodic box: x(t) = x0 + U t exactly (no forces).
TEST(DemHost, RunsCommandsAndReadsVariables)
{
  Filtration::DemHost *host = make_host();
  const char *deck[] = {"atom_style granular",
                        "atom_modify map array sort 0 0.0",
                        "boundary p p p",
                        "newton off",
                        "communicate single vel yes",
                        "units si",
                        "region box block 0 1 0 1 0 1 units box",
                        "create_box 1 box",
                        "create_atoms 1 single 0.25 0.5 0.5 units box",
                        "set atom 1 diameter 0.01 density 1000",
                        "velocity all set 0.5 0 0 units box",
                        "pair_style none",
                        "fix integrate all nve/sphere",
                        "timestep 0.01",
                        "run 50",
                        "variable x1 equal x[1]"};
  for (const char *line : deck) host->command(line);
  const double expected = 0.25 + 0.5 * 50 * 0.01;
  EXPECT_NEAR(host->variable("x1"), expected, 1e-14);
  EXPECT_TRUE(host->hasVariable("x1"));
  EXPECT_FALSE(host->hasVariable("no_such_variable"));
  delete host;
}

// The plugin's fixes are registered in every host: the deck can create them.
TEST(DemHost, PluginFixesAreRegistered)
{
  Filtration::DemHost *host = make_host();
  for (const char *line :
       {"atom_style granular", "atom_modify map array sort 0 0.0", "units si", "region box block 0 1 0 1 0 1 units box",
        "create_box 1 box", "fix state all filtration/state", "fix out all filtration/boundary x 0 1",
        "variable n_immobile equal f_state[3]"})
    host->command(line);
  EXPECT_EQ(host->variable("n_immobile"), 0.0);
  delete host;
}

// LIGGGHTS resets every fix property/atom value at the first run's set-up: a fluid velocity set
// before the first run must still drive that run (v = u (1 - exp(-dt/tau)) from rest, exactly).
TEST(DemHost, FirstRunKeepsTheCouplingSamples)
{
  Filtration::DemHost *host = make_host();
  for (const char *line :
       {"atom_style granular", "atom_modify map array sort 0 0.0", "boundary p p p", "newton off",
        "communicate single vel yes", "units si", "region box block 0 1 0 1 0 1 units box", "create_box 1 box",
        "create_atoms 1 single 0.25 0.5 0.5 units box", "set atom 1 diameter 0.01 density 1000", "pair_style none",
        "fix drag all filtration/drag law stokes mu 0.05 rho_f 850 flow coupled integrate yes",
        "fix state all filtration/state", "timestep 0.01"})
    host->command(line);
  const double u = 0.5, tau = 1000.0 * 0.01 * 0.01 / (18.0 * 0.05);
  host->setFluidVelocity(0, {u, 0.0, 0.0});
  host->run(1);
  EXPECT_NEAR(host->velocity(0)[0], u * -std::expm1(-0.01 / tau), 1e-15);
  EXPECT_EQ(host->fluidVelocity(0)[0], u);  // kept for the run, not reset to 0
  delete host;
}

// The impulse balance and the Stokes kernel of fix filtration/drag (integrate yes) against the
// general kernel with the plain impulse sum (fix_modify kernel general), on particles that hit a
// wall and bounce (elasticity 0.5), are captured on the other (held at rest from then on), feel
// buoyancy, relax slowly (one heavy particle, dt/tau 0.9) and are inserted in the middle of a run
// with a velocity of their own: the same
// velocities to the bit and the same fluid impulse per particle to rounding, run after run.
TEST(DemHost, ImpulseBalanceMatchesThePlainImpulseSum)
{
  const double dt = 2e-5;
  auto deck = [dt](bool general) {
    // a screen: fix insert/pack's set-up prints to it unchecked (LIGGGHTS 3.8 crashes on -screen none)
    Filtration::DemHost *host = new Filtration::DemHost(MPI_COMM_WORLD, {"-log", "none", "-screen", "/dev/null"});
    for (const char *line :
         {"atom_style granular",
          "atom_modify map array sort 0 0.0",
          "boundary p f p",
          "newton off",
          "communicate single vel yes",
          "units si",
          "region box block 0 1e-3 0 1e-3 0 1e-3 units box",
          "create_box 2 box",
          "fix m1 all property/global elasticity peratomtypepair 2 0.5 0.5 0.5 0.5",
          "pair_style none",
          "fix drag all filtration/drag law stokes mu 0.05 rho_f 850 flow coupled buoyancy 0 -9.81 0 integrate yes",
          "fix state all filtration/state",
          "fix lo all wall/gran model impulse tangential off cohesion capture primitive type 2 yplane 0.0",
          "fix hi all wall/gran model impulse tangential off primitive type 2 yplane 1e-3",
          "create_atoms 1 single 2e-4 1.2e-5 5e-4 units box",
          "create_atoms 1 single 5e-4 9.9e-4 5e-4 units box",
          "create_atoms 1 single 8e-4 5e-4 3e-4 units box",
          "create_atoms 1 single 3e-4 3e-5 7e-4 units box",
          "set type 1 diameter 1e-5 density 2500",
          "set atom 3 diameter 5e-5 density 8000",  // tau 2.2e-5 s ~ dt: still relaxing at the runs' ends
          "fix pts all particletemplate/sphere 15485863 volume_limit 1e-30 atom_type 1 density constant 2500 "
          "radius constant 5e-6",
          "fix pdd all particledistribution/discrete 32452843 1 pts 1.0",
          "region release block 1e-4 9e-4 4e-4 6e-4 1e-4 9e-4 units box volume_limit 1e-30"})
      host->command(line);
    if (general) host->command("fix_modify drag kernel general");
    host->command("timestep " + std::to_string(dt));
    return host;
  };
  Filtration::DemHost *fast = deck(false), *plain = deck(true);
  // fluid: down onto the capturing wall, up into the bouncing one, across
  const Filtration::Vec3 flows[] = {{0.01, -0.05, 0.0}, {0.0, 0.08, 0.002}, {0.02, 0.0, -0.01}, {0.0, -0.2, 0.0}};
  int held = 0;
  for (int run = 0; run < 3; ++run) {
    if (run == 1)  // inserted at the next run's first step, after its first half kick
      for (Filtration::DemHost *h : {fast, plain})
        h->command("fix ins all insert/pack seed 10009 distributiontemplate pdd vel constant 0.03 -0.01 0.004 "
                   "insert_every once overlapcheck yes all_in yes particles_in_region 4 region release");
    for (Filtration::DemHost *h : {fast, plain}) {
      for (int i = 0; i < h->nLocal(); ++i) h->setFluidVelocity(i, flows[(h->tag(i) - 1) % 4]);
      h->run(run == 0 ? 2 : 7);  // the first run ends before any capture: the Stokes kernel throughout
    }
    ASSERT_EQ(fast->nLocal(), plain->nLocal());
    held = 0;
    for (int i = 0; i < fast->nLocal(); ++i) {
      int j = plain->nLocal() - 1;
      while (j >= 0 && plain->tag(j) != fast->tag(i)) --j;
      ASSERT_GE(j, 0);
      const Filtration::Vec3 v = fast->velocity(i), J = fast->takeFluidImpulse(i), Jp = plain->takeFluidImpulse(j);
      held += fast->state(i) == Filtration::IMMOBILISED;
      const double m = fast->mass(i);
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(v[k], plain->velocity(j)[k]) << "tag " << fast->tag(i) << " run " << run;
        // the balance's rounding: that of m v and of the impulse, whichever is larger
        const double scale = std::max(std::fabs(Jp[k]), m * std::fabs(v[k])) + 1e-30;
        EXPECT_NEAR(J[k], Jp[k], 1e-12 * scale) << "tag " << fast->tag(i) << " run " << run << " k " << k;
      }
    }
  }
  EXPECT_EQ(fast->nLocal(), 7);  // 4 created, 3 inserted (one of the 4 is in the region)
  EXPECT_GE(held, 1);            // captured on y = 0
  std::printf("  %d particles, %d held, impulses and velocities of the balance kernel = plain sum\n", fast->nLocal(),
              held);
  delete fast;
  delete plain;
}

}  // namespace
