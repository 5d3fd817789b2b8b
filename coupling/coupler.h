/* Coupler: one coupling interval between LIGGGHTS (DemHost) and a fluid (FluidField), on any
   number of ranks; LIGGGHTS and the fluid may split the domain differently.

     exchange():  every particle is located on the rank owning its cell: its own rank first (the
                  last cell as the hint), otherwise only the ranks whose mesh part's bounding box
                  contains it are asked (owner-based point-to-point, no global arrays). Particles
                  found on no rank are outside the mesh: removed from LIGGGHTS and counted.
                  The owner samples the fluid velocity for the drag fix; particles larger than
                  apThreshold cells sample M auxiliary points instead (their average velocity
                  for the drag, -A_hp sum p_i n_i as a pressure force) when all points lie on
                  the owner's part.
     advance():   N DEM steps (the drag fix integrates the stiff drag exactly each step)
     feedback():  momentum source from the drag impulse the particles actually received over the
                  interval, sent to the cell where the particle was sampled (the phases exchange
                  exactly opposite momentum), split implicit/explicit with the law's coefficient;
                  deposit field from the immobilised particles, computed by every rank whose
                  part the particle overlaps.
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
  Coupler(DemHost &dem, FluidField &fluid, const CouplingSettings &settings, MPI_Comm comm = MPI_COMM_WORLD);

  void exchange();
  void advance();
  void feedback();

  long removedOutside() const { return removedOutside_; }
  long withAuxiliaryPoints() const { return withAuxiliaryPoints_; }   // this rank's, last exchange
  long sampledRemotely() const { return sampledRemotely_; }           // this rank's, last exchange
  //- Force on the fluid from this rank's particles in the last feedback [N]
  const Vec3 &lastFluidForce() const { return lastFluidForce_; }

  struct Sample
  {
    long tag;
    int found;
    long cell;        // on the owner rank
    double u[3];      // fluid velocity for the drag
    double Fp[3];     // auxiliary-point pressure force
    int withPoints;
  };

private:
  DemHost &dem_;
  FluidField &fluid_;
  CouplingSettings settings_;
  MPI_Comm comm_;
  int rank_ = 0, nprocs_ = 1;
  std::vector<Vec3> boundsLo_, boundsHi_;   // every rank's mesh part
  std::vector<Vec3> apNormals_;
  std::map<long, long> hint_;               // last local cell of each particle
  long removedOutside_ = 0, withAuxiliaryPoints_ = 0, sampledRemotely_ = 0;
  Vec3 lastFluidForce_ = {0, 0, 0};

  Sample sampleHere(long tag, const Vec3 &x, double r, long cell) const;
  std::vector<int> ranksHolding(const Vec3 &lo, const Vec3 &hi) const;
};

}  // namespace Filtration

#endif
