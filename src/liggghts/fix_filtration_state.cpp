#include "fix_filtration_state.h"

#include <mpi.h>
#include <cmath>
#include <string>
#include <vector>
#include "atom.h"
#include "error.h"
#include "fix_property_atom.h"
#include "modify.h"
#include "particle_state.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace Filtration;

namespace {
inline double dot(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
}

FixFiltrationState::FixFiltrationState(LAMMPS *lmp, int narg, char **arg)
  : Fix(lmp, narg, arg), state(NULL), capturedBy(NULL), contact(NULL)
{
  if (narg != 3) error->all(FLERR, "Illegal fix filtration/state command: expected 'fix ID group filtration/state'");
  if (!atom->rmass_flag) error->all(FLERR, "fix filtration/state needs per-particle masses (atom_style granular)");
  vector_flag = 1;
  size_vector = 3 + atom->ntypes;
  global_freq = 1;
  extvector = 0;
}

FixPropertyAtom *FixFiltrationState::property(const char *name, const char *kind, int ncomponents)
{
  FixPropertyAtom *p = static_cast<FixPropertyAtom *>(
      modify->find_fix_property(name, "property/atom", kind, ncomponents, 0, style, false));
  if (p) return p;
  // restart yes, ghosts communicated (pair contacts read the partner's state), defaults 0
  std::vector<std::string> args = {name, "all", "property/atom", name, kind, "yes", "yes", "no"};
  for (int k = 0; k < ncomponents; ++k) args.push_back("0");
  std::vector<char *> argv;
  for (auto &a : args) argv.push_back(&a[0]);
  return modify->add_fix_property_atom(static_cast<int>(argv.size()), argv.data(), style);
}

void FixFiltrationState::post_create()
{
  state = property(STATE_PROPERTY, "scalar", 1);
  capturedBy = property(CAPTURED_BY_PROPERTY, "scalar", 1);
  contact = property(CONTACT_PROPERTY, "vector", C_SIZE);
}

void FixFiltrationState::init()
{
  dragCoefficient = static_cast<FixPropertyAtom *>(
      modify->find_fix_property(DRAG_COEFFICIENT_PROPERTY, "property/atom", "scalar", 0, 0, style, false));
}

int FixFiltrationState::setmask()
{
  return PRE_INITIAL_INTEGRATE | POST_INTEGRATE | PRE_FORCE | PRE_FINAL_INTEGRATE;
}

// Ghost copies (other ranks, periodic images) get their state here, after a re-neighbouring has
// made new ones and before the pair contacts read it: a stale "immobilised" copy would capture a
// mobile particle in mid-flow.
void FixFiltrationState::pre_force(int)
{
  state->do_forward_comm();
}

void FixFiltrationState::setup_pre_force(int vflag)
{
  pre_force(vflag);
}

// The first half step of a run uses the forces of its set-up, which no pre_final_integrate has
// seen (and other fixes' set-up may add force after ours): hold immobilised particles again.
void FixFiltrationState::pre_initial_integrate()
{
  const double *s = state->vector_atom;
  for (int i = 0; i < atom->nlocal; ++i)
    if ((atom->mask[i] & groupbit) && s[i] == IMMOBILISED) hold(i);
}

// Before the forces of a step: no fibre contact seen yet.
void FixFiltrationState::post_integrate()
{
  double **rec = contact->array_atom;
  for (int i = 0; i < atom->nlocal; ++i) rec[i][C_WALLTYPE] = 0.0;
}

void FixFiltrationState::hold(int i)
{
  for (int k = 0; k < 3; ++k) {
    atom->v[i][k] = atom->f[i][k] = 0.0;
    if (atom->omega) atom->omega[i][k] = 0.0;
    if (atom->torque) atom->torque[i][k] = 0.0;
  }
}

void FixFiltrationState::applyFibreContact(int i)
{
  double *s = state->vector_atom;
  const double *rec = contact->array_atom[i];
  double *f = atom->f[i], *v = atom->v[i];
  const double *n = rec + C_NX;
  // external force: the total less the normal force this contact applied (along -n_w)
  double Fext[3], Ft[3], vt[3];
  for (int k = 0; k < 3; ++k) Fext[k] = f[k] + rec[C_FN] * n[k];
  const double N = dot(Fext, n), vn = dot(v, n);
  for (int k = 0; k < 3; ++k) {
    Ft[k] = Fext[k] - N * n[k];
    vt[k] = v[k] - vn * n[k];
  }
  const double Ft_mag = std::sqrt(dot(Ft, Ft));

  if (s[i] == IMMOBILISED) {
    if (Ft_mag <= rec[C_FSTICK]) {                   // below the sticking barrier: stays
      hold(i);
      return;
    }
    s[i] = GLIDING;                                  // blow-off
  } else {
    s[i] = GLIDING;
  }
  if (N <= 0.0) return;                              // not pressed on the wall: no friction

  // Eq. 17-18 at velocity level: w is the glide velocity the step would give without friction;
  // kinetic friction -eta N w/|w| opposes it (taking w rather than u_t keeps a large tangential
  // push, e.g. an impact, from making friction reverse the glide); when the friction impulse of
  // the step would stop the glide, the particle is immobilised (Eq. 18).
  // With drag (fix filtration/drag), friction slows a glide only by what the drag does not
  // give back within the step: tau (1 - exp(-dt/tau)) eta N / m instead of dt eta N / m, so a
  // stiff particle (tau << dt) keeps gliding exactly when its drag beats friction.
  const double dt_m = update->dt / atom->rmass[i];
  const double beta = dragCoefficient ? dragCoefficient->vector_atom[i] : 0.0;
  const double tau = beta > 0.0 ? atom->rmass[i] / beta : 0.0;
  const double relax = tau > 0.0 ? -std::expm1(-update->dt / tau) * tau / update->dt : 1.0;
  const double Ff = rec[C_ETA] * N * relax;
  double w[3];
  for (int k = 0; k < 3; ++k) w[k] = vt[k] + dt_m * Ft[k];
  const double w_mag = std::sqrt(dot(w, w));
  if (w_mag <= dt_m * Ff) {
    s[i] = IMMOBILISED;
    capturedBy->vector_atom[i] = rec[C_WALLTYPE];
    hold(i);
    return;
  }
  for (int k = 0; k < 3; ++k) f[k] -= Ff * w[k] / w_mag;
}

void FixFiltrationState::pre_final_integrate()
{
  double *s = state->vector_atom;
  double **rec = contact->array_atom;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    if (rec[i][C_WALLTYPE] > 0.0) applyFibreContact(i);
    else if (s[i] == GLIDING) s[i] = MOBILE;          // left the wall
    else if (s[i] == IMMOBILISED) hold(i);             // captured on touch or by a deposit
  }
  state->do_forward_comm();
}

double FixFiltrationState::compute_vector(int n)
{
  const double *s = state->vector_atom, *by = capturedBy->vector_atom;
  double local = 0.0, total = 0.0;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (n < 3) local += static_cast<int>(s[i]) == n ? 1.0 : 0.0;
    else local += (s[i] == IMMOBILISED && static_cast<int>(by[i]) == n - 2) ? 1.0 : 0.0;
  }
  MPI_Allreduce(&local, &total, 1, MPI_DOUBLE, MPI_SUM, world);
  return total;
}
