#include "fix_filtration_state.h"

#include <mpi.h>
#include "atom.h"
#include "error.h"
#include "fix_property_atom.h"
#include "modify.h"
#include "particle_state.h"

using namespace LAMMPS_NS;
using namespace FixConst;

FixFiltrationState::FixFiltrationState(LAMMPS *lmp, int narg, char **arg)
  : Fix(lmp, narg, arg), state(NULL)
{
  if (narg != 3) error->all(FLERR, "Illegal fix filtration/state command: expected 'fix ID group filtration/state'");
  nevery = 1;
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extvector = 0;
}

void FixFiltrationState::post_create()
{
  state = static_cast<FixPropertyAtom *>(modify->find_fix_property(
      Filtration::STATE_PROPERTY, "property/atom", "scalar", 0, 0, style, false));
  if (state) return;
  // restart yes, ghosts communicated (pair contacts read the partner's state), default MOBILE
  const char *fixarg[] = {Filtration::STATE_PROPERTY, "all", "property/atom", Filtration::STATE_PROPERTY,
                          "scalar", "yes", "yes", "no", "0"};
  state = modify->add_fix_property_atom(9, const_cast<char **>(fixarg), style);
}

int FixFiltrationState::setmask()
{
  return END_OF_STEP;
}

void FixFiltrationState::end_of_step()
{
  const double *s = state->vector_atom;
  double **v = atom->v, **f = atom->f, **omega = atom->omega, **torque = atom->torque;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit) || s[i] != Filtration::IMMOBILISED) continue;
    for (int k = 0; k < 3; ++k) {
      v[i][k] = f[i][k] = 0.0;
      if (omega) omega[i][k] = 0.0;
      if (torque) torque[i][k] = 0.0;
    }
  }
  state->do_forward_comm();
}

double FixFiltrationState::compute_vector(int n)
{
  const double *s = state->vector_atom;
  double local = 0.0, total = 0.0;
  for (int i = 0; i < atom->nlocal; ++i)
    if (static_cast<int>(s[i]) == n) local += 1.0;
  MPI_Allreduce(&local, &total, 1, MPI_DOUBLE, MPI_SUM, world);
  return total;
}
