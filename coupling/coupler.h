/* Coupler: one coupling interval between a DEM code (ParticleSet: LIGGGHTS through DemHost) and a
   fluid (FluidField), on any number of ranks; the DEM and the fluid may split the domain
   differently. It includes no LIGGGHTS or OpenFOAM header (tests/cpp/test_coupler_core.cpp runs
   it on analytic particles and fluids).

     exchange():  every particle is sampled where it will be in the middle of the interval's
                  force evaluations ((N + 1)/2 steps on at its velocity; its position where that
                  point is not in the fluid), on the rank owning that cell: its own rank first (the
                  last cell as the hint), otherwise only the ranks whose mesh part's bounding box
                  contains it are asked (owner-based point-to-point, no global arrays). Particles
                  found on no rank are outside the mesh: removed from the DEM and counted.
                  The owner samples the fluid velocity for the drag fix; particles larger than
                  apThreshold cells sample M auxiliary points as well, each on the rank owning
                  it: their average velocity is the drag's (Faxen) when all points lie in the
                  fluid. The pressure force of the chosen model (core/pressure_force.h) comes
                  from the same samples, also for particles touching a wall. Deposits (with a
                  deposit field) take the load of the chosen model (core/deposit_load.h) instead.
     advance():   N DEM steps (the drag fix integrates the stiff drag exactly each step); with a
                  ramp, the frozen flow scaled up every rampEvery intervals
     feedback():  momentum source from the fluid impulse (drag and pressure force) the particles
                  actually received over the interval, sent to the cell where the particle was sampled (the phases exchange
                  exactly opposite momentum), split implicit/explicit with the law's coefficient
                  (immobilised particles are left out when a deposit field carries their
                  resistance as Darcy drag); with a law without Re the DEM sums the sources of
                  the particles sampled on their own rank per cell in its last half kick
                  (core/folded_sources.h), and only the others take a pass here;
                  deposit field from the immobilised particles, computed by every rank whose
                  part the particle overlaps.
*/
#ifndef FILTRATION_COUPLER_H
#define FILTRATION_COUPLER_H

#include <mpi.h>
#include <array>
#include <map>
#include <vector>
#include "core/deposit_field.h"
#include "core/deposit_load.h"
#include "core/drag_laws.h"
#include "core/fluid_field.h"
#include "core/folded_sources.h"
#include "core/pressure_force.h"
#include "core/particle_set.h"

namespace Filtration {

struct CouplingSettings
{
  DragLaw law = DragLaw::stokes;
  double mu = 0.0;  // dynamic viscosity [Pa s]
  long demStepsPerInterval = 1;
  bool momentumFeedback = true;
  bool deposit = false;
  DepositMode depositMode = DepositMode::paper;
  double apThreshold = 1.0;  // d_p / d_cell above which a particle samples auxiliary points
  int apPoints = 48;         // M (multiples of 24: exact for linear pressure)
  PressureForce pressureForce = PressureForce::undisturbedStress;
  DepositLoad depositLoad = DepositLoad::stokes;  // the fluid's load on deposits (core/deposit_load.h)
  bool releaseAtFluidVelocity = false;            // new particles start with the fluid velocity sampled for them
  bool foldSources = true;  // a law without Re: the DEM sums the sources in its last half kick (folded_sources.h)
  // a frozen creeping flow raised step by step (Stokes flow is linear in its driving): every
  // rampEvery intervals the drag fix's fluid velocity is scaled by rampGrowth more (fix_modify
  // drag scale S) and the deck variable flow_scale set to S; 0: off
  long rampEvery = 0;
  double rampGrowth = 1.0;
};

class Coupler
{
public:
  Coupler(ParticleSet &dem, FluidField &fluid, const CouplingSettings &settings, MPI_Comm comm = MPI_COMM_WORLD);

  void exchange();
  void advance();
  void feedback();

  long removedOutside() const { return removedOutside_; }
  double flowScale() const { return flowScale_; }
  void setRemovedOutside(long n) { removedOutside_ = n; }            // a restart continues the count
  long withAuxiliaryPoints() const { return withAuxiliaryPoints_; }  // this rank's, last exchange
  long sampledRemotely() const { return sampledRemotely_; }          // this rank's, last exchange
  //- Wall time spent rebuilding the deposit field (overlaps, smoothing, particleDrag) [s]
  double depositSeconds() const { return depositSeconds_; }
  //- Force on the fluid from this rank's particles in the last feedback [N]
  const Vec3 &lastFluidForce() const { return lastFluidForce_; }
  //- the last feedback rebuilt the deposit field (the deposits changed)
  bool depositChanged() const { return depositChanged_; }
  //- the last feedback took this rank's sources as the DEM summed them (core/folded_sources.h)
  bool sourcesFolded() const { return sourcesFolded_; }

private:
  ParticleSet &dem_;
  FluidField &fluid_;
  CouplingSettings settings_;
  MPI_Comm comm_;
  int rank_ = 0, nprocs_ = 1;
  std::vector<Vec3> boundsLo_, boundsHi_;  // every rank's mesh part
  std::vector<Vec3> apNormals_;
  std::vector<int> apAntipodes_;
  long removedOutside_ = 0, withAuxiliaryPoints_ = 0, sampledRemotely_ = 0;
  long intervals_ = 0;
  double flowScale_ = 1.0;
  Vec3 lastFluidForce_ = {0, 0, 0};
  bool depositChanged_ = false;
  bool sourcesFolded_ = false;
  double depositSeconds_ = 0.0;
  //- the sources the DEM summed in the interval's last half kick (core/folded_sources.h)
  FoldedSources fold_;
  // the sphere-cell overlaps of the deposits present at the last rebuild, by (x, y, z, r): held
  // deposits do not move, so a rebuild computes only the new ones (else O(n^2) over a plugging run);
  // with the deposit's tag and the rank that owns it, to send it its load (depositLoad darcy)
  struct CachedDeposit
  {
    CellFractions cells;
    long tag;
    int owner;
  };
  std::map<std::array<double, 4>, CachedDeposit> overlapCache_;
  //- depositLoad darcy: each deposit's load integrated over its own overlaps, sum_c V_ic (K h)_c,
  //  by tag, for the deposits this rank owns (collective; empty before the first deposit field)
  std::map<long, Vec3> depositLoads() const;
  double depositMark_[6] = {-1, 0, 0, 0, 0, 0};  // what the deposit field was last built from

  // a fluid sample at one point (a particle centre or one of its auxiliary points)
  struct PointQuery
  {
    int slot;   // index in the requester's query list
    long hint;  // the cell the point was found in last, on rank `owner`; -1: search
    int owner;  // that rank, -1: none
    double x[3];
  };
  struct PointValue  // as sent back by the owner
  {
    int slot;
    long cell;
    double u[3];
    double p;
    double f[3];
    double cellSize;
    double R, phi;  // the cell's Darcy resistance and deposit field, only when asked
  };
  struct PointSample
  {
    int rank;  // owner of the cell, -1: the point is on no rank's part (outside the fluid)
    long cell;
    Vec3 u;
    double p;  // only when asked for
    Vec3 f;    // stress divergence, only when asked for
    double cellSize;
    double R = 0.0, phi = 0.0;  // Darcy resistance [1/s] and deposit field, only when asked for
  };
  enum Asked { velocityOnly = 0, withPressure = 1, withStress = 2, withDarcy = 4 };
  //- Sample every query point on the rank owning it (collective: every rank calls it, also with
  //  no queries). First where it was found last, by a walk from that cell on that rank (no search:
  //  a point owned elsewhere costs a message, not a search on each rank); the rest by a search
  //  here, else on the ranks whose bounding box holds it. auxiliary (points around a particle,
  //  walked from its centre's cell): the walk is carried across periodic sides to the point's
  //  image there, the search takes its image in the DEM box, and a walk that ends at a wall
  //  settles the point as outside the fluid, unsearched (one taken for outside only makes its
  //  particle keep its centre sample).
  std::vector<PointSample> resolve(const std::vector<PointQuery> &queries, int asked, bool auxiliary = false) const;
  std::vector<int> ranksHolding(const Vec3 &lo, const Vec3 &hi) const;
};

}  // namespace Filtration

#endif
