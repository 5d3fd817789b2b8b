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
#include "core/particle_set.h"

namespace LAMMPS_NS {
class LAMMPS;
class FixPropertyAtom;
class FixFiltrationDrag;
}  // namespace LAMMPS_NS

namespace Filtration {

class DemHost : public ParticleSet
{
public:
  // args: LIGGGHTS command-line arguments (-var, -log, -screen, ...), without the program name.
  DemHost(MPI_Comm comm, const std::vector<std::string> &args);
  ~DemHost();
  DemHost(const DemHost &) = delete;
  DemHost &operator=(const DemHost &) = delete;

  void file(const std::string &deck);     // run an input deck
  void command(const std::string &line);  // run one command (the next run sets up again)
  //- A command that leaves the last run's set-up valid (fix_modify of a coefficient, variable):
  //  the next run continues without LIGGGHTS's set-up
  void setting(const std::string &line);
  double variable(const std::string &name);  // evaluate an equal-style deck variable
  bool hasVariable(const std::string &name);

  LAMMPS_NS::LAMMPS *lammps() { return lmp_; }

  // the particles (ParticleSet): LIGGGHTS' per-atom arrays, bound again after every command
  long tag(int i) const override;
  double timestep() const override;
  //- Advance `steps` DEM steps. Only the first run, and a run after a command() (atoms removed,
  //  a restart written, a deck read), sets up (re-neighbouring, ghosts, set-up forces, mesh
  //  walls); the others continue where the last one stopped (`run N pre no`).
  void run(long steps) override;
  //- Remove particles by tag (all ranks call it); returns how many were removed in all.
  long remove(const std::vector<long> &tags) override;
  //- fix_modify drag scale s, and the deck variable flow_scale (for the deck's own use)
  void setFlowScale(double s) override;
  //- fix filtration/drag folds the sources into its Stokes kernel's last half kick (asked for
  //  each run; the set-up's own run 0 before the first does not take it)
  bool foldSources(FoldedSources *target) override;
  //- Particles not immobilised, on all ranks, and those fix filtration/inject has still to create (collective)
  long countMoving();
  long countAll();  // particles on all ranks
  long pendingInsertions() const override;
  //- Evaluate equal-style deck variables (all ranks) and write them with `extra` as one JSON
  //  object {"NAME": value, ...} to path (rank 0).
  void writeVariables(const std::vector<std::string> &names, const std::string &path,
                      const std::vector<std::pair<std::string, double>> &extra = {});

private:
  LAMMPS_NS::LAMMPS *lmp_;
  bool setUp_ = false;             // the last run's set-up still holds
  FoldedSources *fold_ = nullptr;  // the coupler's fold request for the next run
  std::vector<LAMMPS_NS::FixFiltrationDrag *> dragFixes() const;
  void execute(const std::string &line);
  //- Before the first run: LIGGGHTS' first set-up resets the property/atom values, so it is run
  //  alone (run 0) with the coupling's samples kept across it
  void setUpFirstRun();
  //- Bind the per-atom arrays and coupling properties again, after every command, run and deck
  //  (LIGGGHTS moves arrays as it grows them; fixes may be redefined between runs)
  void bindProperties();
  double *property(const char *name, int ncomponents) const;  // its contiguous values, or null
  [[noreturn]] double *missingProperty() const override;
};

}  // namespace Filtration

#endif
