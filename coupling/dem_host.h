/* DemHost: one LIGGGHTS instance hosted as a library, with the filtration plugin loaded.

   The same hosting code serves the DEM-only driver and the coupled solver: it creates LIGGGHTS on
   a communicator, registers the plugin's fixes, runs decks and commands, and reads results back
   from equal-style deck variables. The plugin's contact models are registered when
   libfiltration_liggghts.so loads (it is linked into every host).
*/
#ifndef FILTRATION_DEM_HOST_H
#define FILTRATION_DEM_HOST_H

#include <mpi.h>
#include <string>
#include <utility>
#include <vector>
#include "core/auxiliary_points.h"

namespace LAMMPS_NS { class LAMMPS; class FixPropertyAtom; }

namespace Filtration {

class DemHost
{
public:
  // args: LIGGGHTS command-line arguments (-var, -log, -screen, ...), without the program name.
  DemHost(MPI_Comm comm, const std::vector<std::string> &args);
  ~DemHost();
  DemHost(const DemHost &) = delete;
  DemHost &operator=(const DemHost &) = delete;

  void file(const std::string &deck);          // run an input deck
  void command(const std::string &line);       // run one command (the next run sets up again)
  //- A command that leaves the last run's set-up valid (fix_modify of a coefficient, variable):
  //  the next run continues without LIGGGHTS's set-up
  void setting(const std::string &line);
  double variable(const std::string &name);    // evaluate an equal-style deck variable
  bool hasVariable(const std::string &name);

  LAMMPS_NS::LAMMPS *lammps() { return lmp_; }

  // The particles this rank owns, as the coupling layer sees them (index 0 .. nLocal()-1; valid
  // until the next run, which may migrate or remove particles).
  int nLocal() const;
  long tag(int i) const;
  Vec3 position(int i) const;
  Vec3 position(int i, double lead) const;   // where a particle will be after `lead` seconds at its velocity
  Vec3 wrapped(const Vec3 &x) const;         // x mapped into the box across its periodic sides
  Vec3 velocity(int i) const;
  double radius(int i) const;
  double mass(int i) const;
  int state(int i) const;                          // particle_state.h; MOBILE without fix filtration/state
  void setVelocity(int i, const Vec3 &v);
  void setFluidVelocity(int i, const Vec3 &u);     // needs fix filtration/drag ... flow coupled
  void setFluidForce(int i, const Vec3 &F);        // other fluid force (auxiliary-point pressure)
  Vec3 takeFluidImpulse(int i);                     // drag impulse since the last call, then reset
  Vec3 fluidVelocity(int i) const;                 // as set by setFluidVelocity
  //- The rank and cell that sampled particle i (travels with it between ranks); rank -1: none
  void setSampleOwner(int i, int rank, long cell);
  void sampleOwner(int i, int &rank, long &cell) const;
  double timestep() const;
  //- x and its periodic images (across each periodic side of the DEM box within r of it)
  std::vector<Vec3> periodicImages(const Vec3 &x, double r) const;
  //- Advance `steps` DEM steps. Only the first run, and a run after a command() (atoms removed,
  //  a restart written, a deck read), sets up (re-neighbouring, ghosts, set-up forces, mesh
  //  walls); the others continue where the last one stopped (`run N pre no`).
  void run(long steps);
  //- Remove particles by tag (all ranks call it); returns how many were removed in all.
  long remove(const std::vector<long> &tags);
  //- Particles not immobilised, on all ranks (collective)
  long countMoving();
  long countAll();                          // particles on all ranks
  //- Evaluate equal-style deck variables (all ranks) and write them with `extra` as one JSON
  //  object {"NAME": value, ...} to path (rank 0).
  void writeVariables(const std::vector<std::string> &names, const std::string &path,
                      const std::vector<std::pair<std::string, double>> &extra = {});
  //- Look the per-particle coupling properties up once (fixes may be redefined between runs):
  //  call before a pass over the particles; the accessors then cost no search.
  void bindProperties();

private:
  LAMMPS_NS::LAMMPS *lmp_;
  bool setUp_ = false;                      // the last run's set-up still holds
  void execute(const std::string &line);
  class LAMMPS_NS::FixPropertyAtom *property(const char *name, int ncomponents) const;
  class LAMMPS_NS::FixPropertyAtom *required(class LAMMPS_NS::FixPropertyAtom *p) const;
  class LAMMPS_NS::FixPropertyAtom *state_ = nullptr, *fluidVelocity_ = nullptr, *fluidForce_ = nullptr,
                                   *fluidImpulse_ = nullptr, *sampleOwner_ = nullptr;
};

}  // namespace Filtration

#endif
