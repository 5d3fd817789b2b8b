/* FoldedSources: the particles' momentum sources summed per cell by the DEM in the last half kick
   of a coupling interval, instead of in a pass of the coupler's own (Coupler::feedback).

   A particle sampled in cell c of this rank, with drag coefficient beta = 3 pi mu d phi (phi
   constant: a law without Re), fluid velocity u and interval impulse J (mean drag D = J / T),
   adds
       beta         to cells[4 c]
       beta u - D   to cells[4 c + 1 .. 3]
   so the cell's source is Ksp = sum beta / (rho V), F = sum (beta u - D) / (rho V), the sum of
   each particle's (core/momentum_exchange.h) up to round-off. Its impulse is then taken (set to
   0), as ParticleSet::takeFluidImpulse would. The particles the fold cannot take (sampled on
   another rank, or not yet) are listed in `rest` for the coupler's pass. The DEM folds only a
   rank without immobilised particles (no deposit is summed as a source). The coupler fills
   the inputs and zeroes the cells; the DEM sets `done` when the run's last half kick folded
   them (otherwise nothing was summed or taken, and the coupler takes every particle itself).
*/
#ifndef FILTRATION_FOLDED_SOURCES_H
#define FILTRATION_FOLDED_SOURCES_H

#include <vector>
#include "auxiliary_points.h"

namespace Filtration {

struct FoldedSources
{
  // inputs (the coupler's)
  int rank = 0;               // the rank whose cells are summed
  double betaPerD = 0.0;      // beta / d: 3 pi mu phi [kg/(m s)]
  double perInterval = 0.0;   // 1 / T, T the interval [1/s]
  std::vector<double> cells;  // 4 per cell of this rank, zero on entry
  // outputs (the DEM's)
  bool done = false;
  std::vector<int> rest;  // local indices of the particles not summed, in index order
  Vec3 drag = {0, 0, 0};  // sum of D over the summed particles [N]
};

}  // namespace Filtration

#endif
