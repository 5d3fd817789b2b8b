// Shared opening of the LIGGGHTS decks the C++ tests build command by command.
#ifndef FILTRATION_DEM_TEST_SUPPORT_H
#define FILTRATION_DEM_TEST_SUPPORT_H

#include <cstdio>
#include <string>
#include "cartesian_field.h"
#include "coupler.h"
#include "dem_host.h"

namespace FiltrationTest {

//- Granular atoms in SI units in the box [lo, hi]^3, no pair style; extra commands (e.g. a
//  processors grid) go before the box is created.
inline void openDeck(Filtration::DemHost &dem, const std::string &lo, const std::string &hi,
                     const std::string &boundary = "f f f", const std::string &beforeBox = "")
{
  for (const std::string &line :
       {std::string("atom_style granular"), std::string("atom_modify map array sort 0 0.0"), "boundary " + boundary,
        std::string("newton off"), std::string("communicate single vel yes"), std::string("units si"), beforeBox,
        "region box block " + lo + " " + hi + " " + lo + " " + hi + " " + lo + " " + hi + " units box",
        std::string("create_box 1 box"), std::string("pair_style none")})
    if (!line.empty()) dem.command(line);
}

//- Coupled Stokes drag and the integrator: what every coupler test deck ends with. integrates:
//  the drag fix integrates (integrate yes, as the scene decks; its impulse balance) instead of
//  nve/sphere beside it.
inline void coupledDrag(Filtration::DemHost &dem, double mu, double rho_f, double dt, bool integrates = false)
{
  dem.command("fix drag all filtration/drag law stokes mu " + std::to_string(mu) + " rho_f " + std::to_string(rho_f) +
              " flow coupled" + (integrates ? " integrate yes" : ""));
  if (!integrates) dem.command("fix integrate all nve/sphere");
  char step[32];
  std::snprintf(step, sizeof step, "%.17g", dt);  // to_string's 6 decimals would round 1e-7 to 0
  dem.command(std::string("timestep ") + step);
}

//- Fluid at rest with the linear pressure 2e5 Pa + G.x on the grid [lo, hi] of n cells, held
//  by a body force G: its stress divergence -grad p + mu lap u is -G.
inline Filtration::CartesianField quiescentLinearPressure(const Filtration::Vec3 &lo, const Filtration::Vec3 &hi,
                                                          const std::array<int, 3> &n, double rho_f,
                                                          const Filtration::Vec3 &G)
{
  return Filtration::CartesianField(
      lo, hi, n, rho_f, [](const Filtration::Vec3 &) { return Filtration::Vec3{0, 0, 0}; },
      [G](const Filtration::Vec3 &x) { return 2e5 + G[0] * x[0] + G[1] * x[1] + G[2] * x[2]; },
      [G](const Filtration::Vec3 &) { return Filtration::Vec3{-G[0], -G[1], -G[2]}; });
}

//- Stokes drag, mu, steps DEM steps per coupling interval, everything else the defaults.
inline Filtration::CouplingSettings stokesCoupling(double mu, long steps)
{
  Filtration::CouplingSettings settings;
  settings.mu = mu;
  settings.demStepsPerInterval = steps;
  return settings;
}

}  // namespace FiltrationTest

#endif
