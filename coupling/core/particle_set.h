/* ParticleSet: what the coupling core needs from a DEM code, and nothing more (FluidField's
   counterpart on the particle side).

   The particles this rank owns are indices 0 .. nLocal()-1 (valid until the next run, which may
   migrate or remove particles). An adapter binds its contiguous per-particle arrays (x, v, radius,
   mass, state and the coupling properties of particle_state.h) and the box; the accessors below
   read and write them inline, since a coupling pass over 1e5 particles makes a dozen of them per
   particle. What differs between DEM codes is virtual: tags, the time step, advancing, removing,
   scaling the flow the drag sees. Adapters: DemHost (LIGGGHTS, coupling/dem_host.h) and, for the
   core's tests, ArrayParticles (tests/cpp/array_particles.h: exact Stokes relaxation).
*/
#ifndef FILTRATION_PARTICLE_SET_H
#define FILTRATION_PARTICLE_SET_H

#include <algorithm>
#include <vector>
#include "auxiliary_points.h"
#include "folded_sources.h"
#include "particle_state.h"

namespace Filtration {

class ParticleSet
{
public:
  virtual ~ParticleSet() = default;

  int nLocal() const { return *nlocal_; }
  virtual long tag(int i) const = 0;
  //- Positions are mapped into the periodic box (a DEM code may wrap them only when it re-neighbours).
  Vec3 position(int i) const { return wrapped({x_[3 * i], x_[3 * i + 1], x_[3 * i + 2]}); }
  //- where a particle will be after `lead` seconds at its velocity
  Vec3 position(int i, double lead) const
  {
    return wrapped(
        {x_[3 * i] + lead * v_[3 * i], x_[3 * i + 1] + lead * v_[3 * i + 1], x_[3 * i + 2] + lead * v_[3 * i + 2]});
  }
  //- x mapped into the box across its periodic sides (as LIGGGHTS' Domain::remap)
  Vec3 wrapped(Vec3 x) const
  {
    for (int k = 0; k < 3; ++k) {
      if (!periodic_[k]) continue;
      while (x[k] < boxLo_[k]) x[k] += boxHi_[k] - boxLo_[k];
      while (x[k] >= boxHi_[k]) x[k] -= boxHi_[k] - boxLo_[k];
      x[k] = std::max(x[k], boxLo_[k]);
    }
    return x;
  }
  //- x and its periodic images (across each periodic side of the box within r of it)
  std::vector<Vec3> periodicImages(const Vec3 &x, double r) const
  {
    std::vector<Vec3> images = {x};
    for (int k = 0; k < 3; ++k) {
      if (!periodic_[k]) continue;
      const double L = boxHi_[k] - boxLo_[k];
      const size_t n = images.size();
      for (size_t j = 0; j < n; ++j) {
        Vec3 y = images[j];
        if (y[k] - r < boxLo_[k])
          y[k] += L;
        else if (y[k] + r > boxHi_[k])
          y[k] -= L;
        else
          continue;
        images.push_back(y);
      }
    }
    return images;
  }
  Vec3 velocity(int i) const { return {v_[3 * i], v_[3 * i + 1], v_[3 * i + 2]}; }
  double radius(int i) const { return radius_[i]; }
  double mass(int i) const { return rmass_[i]; }
  //- particle_state.h; MOBILE (0) where the DEM has no particle states
  int state(int i) const { return state_ ? static_cast<int>(state_[i]) : 0; }
  void setVelocity(int i, const Vec3 &v)
  {
    for (int k = 0; k < 3; ++k) v_[3 * i + k] = v[k];
  }
  //- the fluid velocity the drag relaxes the particle towards
  void setFluidVelocity(int i, const Vec3 &u) { set(required(fluidVelocity_), i, u); }
  //- other fluid force (auxiliary-point pressure)
  void setFluidForce(int i, const Vec3 &F) { set(required(fluidForce_), i, F); }
  //- drag impulse since the last call, then reset
  Vec3 takeFluidImpulse(int i)
  {
    double *a = required(fluidImpulse_) + 3 * i;
    const bool unset = a[0] == FLUID_IMPULSE_UNSET;  // created since the last run: none yet
    const Vec3 J = unset ? Vec3{0, 0, 0} : Vec3{a[0], a[1], a[2]};
    a[0] = a[1] = a[2] = 0.0;
    return J;
  }
  //- as set by setFluidVelocity
  Vec3 fluidVelocity(int i) const
  {
    const double *a = required(fluidVelocity_) + 3 * i;
    return {a[0], a[1], a[2]};
  }
  //- The rank and cell that sampled particle i (travels with it between ranks); rank -1: none
  void setSampleOwner(int i, int rank, long cell)
  {
    double *a = required(sampleOwner_) + 2 * i;
    a[0] = rank;
    a[1] = static_cast<double>(cell);  // exact below 2^53 cells
  }
  void sampleOwner(int i, int &rank, long &cell) const
  {
    const double *a = required(sampleOwner_) + 2 * i;
    rank = static_cast<int>(a[0]);
    cell = static_cast<long>(a[1]);
  }

  virtual double timestep() const = 0;
  //- Advance `steps` DEM steps (all ranks).
  virtual void run(long steps) = 0;
  //- Particles the DEM will still create at later steps (an injection), on all ranks; the same
  //  on every rank, no communication
  virtual long pendingInsertions() const { return 0; }
  //- Remove particles by tag (all ranks call it); returns how many were removed in all.
  virtual long remove(const std::vector<long> &tags) = 0;
  //- Scale the flow the drag relaxes towards by s (a ramp of a frozen flow); all ranks.
  virtual void setFlowScale(double s) = 0;
  //- Ask the DEM to sum the next run's momentum sources into target in its last half kick
  //  (core/folded_sources.h; null: stop). False where the DEM cannot (default).
  virtual bool foldSources(FoldedSources *) { return false; }

protected:
  // the bound arrays (contiguous per-particle blocks; null where the DEM has none)
  const int *nlocal_ = nullptr;
  double *x_ = nullptr, *v_ = nullptr, *radius_ = nullptr, *rmass_ = nullptr;
  double *state_ = nullptr, *fluidVelocity_ = nullptr, *fluidForce_ = nullptr, *fluidImpulse_ = nullptr,
         *sampleOwner_ = nullptr;
  bool periodic_[3] = {false, false, false};
  double boxLo_[3] = {0, 0, 0}, boxHi_[3] = {0, 0, 0};
  //- a coupling property the DEM lacks (no coupled drag): the adapter's error
  [[noreturn]] virtual double *missingProperty() const = 0;

private:
  double *required(double *p) const { return p ? p : missingProperty(); }
  static void set(double *a, int i, const Vec3 &u)
  {
    for (int k = 0; k < 3; ++k) a[3 * i + k] = u[k];
  }
};

}  // namespace Filtration

#endif
