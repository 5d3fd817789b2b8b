#include "fix_filtration_boundary.h"

#include <mpi.h>
#include <cstring>
#include <cstdlib>
#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "error.h"
#include "force.h"

using namespace LAMMPS_NS;
using namespace FixConst;

FixFiltrationBoundary::FixFiltrationBoundary(LAMMPS *lmp, int narg, char **arg)
  : Fix(lmp, narg, arg), dim(0), lo(0.0), hi(0.0)
{
  if (narg != 6)
    error->all(FLERR, "Illegal fix filtration/boundary command: expected 'fix ID group filtration/boundary x|y|z LO HI'");
  if (strlen(arg[3]) != 1 || !strchr("xyz", arg[3][0]))
    error->all(FLERR, "fix filtration/boundary: dimension must be x, y or z");
  dim = arg[3][0] - 'x';
  lo = force->numeric(FLERR, arg[4]);
  hi = force->numeric(FLERR, arg[5]);
  if (!(hi > lo)) error->all(FLERR, "fix filtration/boundary: HI must be larger than LO");
  removed[0] = removed[1] = 0.0;
  vector_flag = 1;
  size_vector = 2;
  global_freq = 1;
  extvector = 0;
  restart_global = 1;
}

int FixFiltrationBoundary::setmask()
{
  return PRE_EXCHANGE;
}

void FixFiltrationBoundary::pre_exchange()
{
  double **x = atom->x;
  const int *mask = atom->mask;
  int nlocal = atom->nlocal;
  double local[2] = {0.0, 0.0};
  int i = 0;
  while (i < nlocal) {
    const int side = !(mask[i] & groupbit) ? -1 : x[i][dim] < lo ? 0 : x[i][dim] > hi ? 1 : -1;
    if (side < 0) { ++i; continue; }
    local[side] += 1.0;
    atom->avec->copy(nlocal - 1, i, 1);  // last atom into slot i; fixes' per-atom data follow
    --nlocal;
  }
  atom->nlocal = nlocal;
  double global[2];
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, world);
  if (global[0] + global[1] > 0.0) {
    removed[0] += global[0];
    removed[1] += global[1];
    bigint nb = nlocal;
    MPI_Allreduce(&nb, &atom->natoms, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    if (atom->map_style) {
      atom->nghost = 0;
      atom->map_init();
      atom->map_set();
    }
  }
}

void FixFiltrationBoundary::post_run()
{
  pre_exchange();
}

void FixFiltrationBoundary::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  const int size = 2 * sizeof(double);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(removed, sizeof(double), 2, fp);
}

void FixFiltrationBoundary::restart(char *buf)
{
  const double *saved = reinterpret_cast<const double *>(buf);
  removed[0] = saved[0];
  removed[1] = saved[1];
}

double FixFiltrationBoundary::compute_vector(int n)
{
  return removed[n];
}
