/* Momentum source of the particles for the fluid, split into an implicit and an explicit part.

   A particle with drag coefficient beta (F_p = beta (u_f - u_p)) in cell c of volume V gives
       Ksp_c += beta / (rho V)         [1/s]    implicit: the solver adds -Ksp U
       F_c   += beta u_p / (rho V)     [m/s2]   explicit
   so the fluid receives rho V (-Ksp u_f + F) = -beta (u_f - u_p) = -F_p: momentum is conserved
   between the phases exactly when the fluid velocity of the cell is the one the drag used.
*/
#ifndef FILTRATION_MOMENTUM_EXCHANGE_H
#define FILTRATION_MOMENTUM_EXCHANGE_H

#include <vector>
#include "fluid_field.h"

namespace Filtration {

struct ParticleDrag
{
  long cell;        // owning cell (-1: not on this rank's mesh; skipped)
  double beta;      // drag coefficient [kg/s]
  Vec3 velocity;    // particle velocity [m/s]
};

inline void addParticleMomentumSource(FluidField &fluid, const std::vector<ParticleDrag> &particles)
{
  for (const ParticleDrag &p : particles) {
    if (p.cell < 0) continue;
    const double scale = p.beta / (fluid.density() * fluid.cellVolume(p.cell));
    fluid.addMomentumSource(p.cell, scale, {scale * p.velocity[0], scale * p.velocity[1], scale * p.velocity[2]});
  }
}

}  // namespace Filtration

#endif
