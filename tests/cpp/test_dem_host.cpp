// DemHost: LIGGGHTS hosted as a library with the plugin loaded, driven by commands.
#include <gtest/gtest.h>
#include <mpi.h>
#include <cmath>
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

}  // namespace
