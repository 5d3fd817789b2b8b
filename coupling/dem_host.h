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
#include <vector>

namespace LAMMPS_NS { class LAMMPS; }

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
  void command(const std::string &line);       // run one command
  double variable(const std::string &name);    // evaluate an equal-style deck variable
  bool hasVariable(const std::string &name);

  LAMMPS_NS::LAMMPS *lammps() { return lmp_; }

private:
  LAMMPS_NS::LAMMPS *lmp_;
};

}  // namespace Filtration

#endif
