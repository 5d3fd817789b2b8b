/* Coupler: one coupling interval between LIGGGHTS (DemHost) and a fluid (FluidField).

     exchange():  locate every particle (its last cell as the hint); particles outside the
                  fluid mesh are removed from LIGGGHTS and counted, never silently lost; each
                  particle gets the fluid velocity of its position for the drag fix; particles
                  larger than apThreshold cells sample M auxiliary points instead: their
                  average velocity for the drag and -A_hp sum p_i n_i as a pressure force
     advance():   N DEM steps (the drag fix integrates the stiff drag exactly each step)
     feedback():  momentum source for the fluid from the drag impulse the particles actually
                  received over the interval (so the phases exchange exactly opposite momentum),
                  split implicit/explicit with the drag law's coefficient; deposit field from
                  the immobilised particles (paper or continuous mode)
   Serial and per-rank: each rank couples the particles it owns with its part of the mesh.
*/
#ifndef FILTRATION_COUPLER_H
#define FILTRATION_COUPLER_H

#include <map>
#include <vector>
#include "core/deposit_field.h"
#include "core/drag_laws.h"
#include "core/fluid_field.h"
#include "dem_host.h"

namespace Filtration {

struct CouplingSettings
{
  DragLaw law = DragLaw::stokes;
  double mu = 0.0;                 // dynamic viscosity [Pa s]
  long demStepsPerInterval = 1;
  bool momentumFeedback = true;
  bool deposit = false;
  DepositMode depositMode = DepositMode::paper;
  double apThreshold = 1.0;        // d_p / d_cell above which a particle samples auxiliary points
  int apPoints = 48;               // M (multiples of 24: exact for linear pressure)
};

class Coupler
{
public:
  Coupler(DemHost &dem, FluidField &fluid, const CouplingSettings &settings);

  void exchange();
  void advance();
  void feedback();

  long removedOutside() const { return removedOutside_; }
  long withAuxiliaryPoints() const { return withAuxiliaryPoints_; }   // in the last exchange
  //- Momentum given to the fluid in the last feedback, summed over this rank's cells [kg m/s^2]
  const Vec3 &lastFluidForce() const { return lastFluidForce_; }

private:
  DemHost &dem_;
  FluidField &fluid_;
  CouplingSettings settings_;
  std::map<long, long> cellOfTag_;   // last cell of each particle: the search hint
  long removedOutside_ = 0;
  long withAuxiliaryPoints_ = 0;
  std::vector<Vec3> apNormals_;
  Vec3 lastFluidForce_ = {0, 0, 0};
};

}  // namespace Filtration

#endif
