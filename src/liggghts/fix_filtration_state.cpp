#include "fix_filtration_state.h"

#include <mpi.h>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <unordered_map>
#include <vector>
#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_filtration_drag.h"
#include "fix_property_atom.h"
#include "force.h"
#include "modify.h"
#include "neighbor.h"
#include "contact_keys.h"
#include "particle_state.h"
#include "step_relaxation.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace Filtration;

namespace {

// walls of one particle in a fixed order, whatever order the wall fixes found them in
bool wallOrderLess(const ContactStep &x, const ContactStep &y)
{
  if (x.partner_type != y.partner_type) return x.partner_type < y.partner_type;
  for (int d = 0; d < 3; ++d)
    if (x.n[d] != y.n[d]) return x.n[d] < y.n[d];
  return false;
}

// steps before a contact whose stick failed (the particle, held, was overloaded by its pushing
// partners) is tried again: a jam pressing on a deposit would otherwise be tried every step
constexpr double STICK_RETRY = 20.0;

}  // namespace

FixFiltrationState::FixFiltrationState(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
  if (narg != 3) error->all(FLERR, "Illegal fix filtration/state command: expected 'fix ID group filtration/state'");
  if (!atom->rmass_flag) error->all(FLERR, "fix filtration/state needs per-particle masses (atom_style granular)");
  vector_flag = 1;
  size_vector = 7 + atom->ntypes;
  global_freq = 1;
  extvector = 0;
}

FixPropertyAtom *FixFiltrationState::property(const char *name, const char *kind, int ncomponents)
{
  FixPropertyAtom *p = static_cast<FixPropertyAtom *>(
      modify->find_fix_property(name, "property/atom", kind, ncomponents, 0, style, false));
  if (p) return p;
  // restart yes, ghosts communicated (contact models read the partner's state), defaults 0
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
  contactForce = property(CONTACT_FORCE_PROPERTY, "vector", 3);
}

void FixFiltrationState::init()
{
  drag = nullptr;
  for (int k = 0; k < modify->nfix; ++k)
    if (std::strcmp(modify->fix[k]->style, "filtration/drag") == 0)
      drag = static_cast<FixFiltrationDrag *>(modify->fix[k]);
  if (drag) drag->setContactSolver(this);
  // only pair contacts read a ghost's state (walls see the owned atoms): with pair_style none
  // (a dilute scene without collisions) the ghosts need none, and 2 ranks skip an exchange a step
  ghostsRead = force->pair != nullptr;
}

int FixFiltrationState::setmask() { return PRE_INITIAL_INTEGRATE | PRE_FORCE | PRE_FINAL_INTEGRATE; }

// A run's set-up recomputes the forces, which hold no contact force: the first half kick gets the
// last step's contact force back (the particle has not moved since it was solved).
void FixFiltrationState::setup(int)
{
  double **f = atom->f, **Fc = contactForce->array_atom;
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->mask[i] & groupbit)
      for (int d = 0; d < 3; ++d) f[i][d] += Fc[i][d];
  countHeld();  // a deck may have set states since the last run
  sweptAtBuild = -1;
}

void FixFiltrationState::countHeld()
{
  const double *s = state->vector_atom;
  heldLocal = 0;
  for (int i = 0; i < atom->nlocal; ++i) heldLocal += (atom->mask[i] & groupbit) && s[i] == IMMOBILISED;
}

void FixFiltrationState::holdAll()
{
  if (heldLocal == 0) return;
  const double *s = state->vector_atom;
  for (int i = 0; i < atom->nlocal; ++i)
    if ((atom->mask[i] & groupbit) && s[i] == IMMOBILISED) hold(i);
}

// Ghost copies (other ranks, periodic images) get their state here, after a re-neighbouring has
// made new ones and before the contact models read it. Without a re-neighbouring the ghosts are
// the same atoms, and pre_final_integrate sent their states after the last change.
void FixFiltrationState::pre_force(int)
{
  registered.clear();
  solved_this_step = false;
  if (ghostsRead && (neighbor->ago == 0 || !ghostsCurrent)) state->do_forward_comm();
  ghostsCurrent = true;
}

void FixFiltrationState::setup_pre_force(int vflag)
{
  ghostsCurrent = false;
  pre_force(vflag);
}

// The first half step of a run uses the forces of its set-up, which no pre_final_integrate has
// seen: hold immobilised particles again.
void FixFiltrationState::pre_initial_integrate() { holdAll(); }

void FixFiltrationState::hold(int i)
{
  if (drag) drag->beforeHold(i);
  for (int k = 0; k < 3; ++k) {
    atom->v[i][k] = atom->f[i][k] = 0.0;
    if (atom->omega) atom->omega[i][k] = 0.0;
    if (atom->torque) atom->torque[i][k] = 0.0;
  }
}

void FixFiltrationState::addContact(int i, int j, int jtype, const double *en, double push_out, double elasticity,
                                    double *lambda_slot)
{
  Registered r;
  r.local_i = i;
  r.local_j = j;
  r.c.i = atom->tag[i];
  r.c.j = j >= 0 ? atom->tag[j] : -1;
  r.c.partner_type = j >= 0 ? atom->type[j] : jtype;
  for (int d = 0; d < 3; ++d) r.c.n[d] = -en[d];
  r.c.push_out = push_out;
  r.c.elasticity = elasticity;
  r.c.lambda = lambda_slot ? *lambda_slot : 0.0;
  r.lambda_slot[0] = lambda_slot;
  registered.push_back(r);
}

void FixFiltrationState::setCohesion(int i, int j, int jtype, const double *en, int kind, double friction,
                                     double sticking, double adhesion, double *stuck_slot, double *seen_slot,
                                     double spring_normal_force)
{
  // seen_slot: the last step the contact was seen, plus 1; not the last step: a fresh contact
  // (LIGGGHTS keeps a primitive wall contact's history for a while after it opened)
  const double step = static_cast<double>(update->ntimestep);
  const bool fresh = *seen_slot != step;
  *seen_slot = step + 1.0;
  if (fresh) *stuck_slot = 0.0;
  Registered *r = nullptr;
  if (!registered.empty()) {
    Registered &last = registered.back();
    if (last.local_i == i && last.local_j == j && !last.stuck_slot[0]) r = &last;
  }
  if (!r) {  // a spring normal model: the normal force is given
    addContact(i, j, jtype, en, 0.0, 0.0, nullptr);
    r = &registered.back();
    r->c.fixed_normal = true;
    r->c.normal_force = spring_normal_force;
  }
  r->c.kind = kind;
  r->c.friction = friction;
  r->c.sticking = sticking;
  r->c.adhesion = adhesion;
  r->stuck_slot[0] = stuck_slot;
  // the slot: 1 stuck, 0 free, -(n + 1) a stick failed at step n (retried STICK_RETRY steps later)
  r->c.stuck = *stuck_slot > 0.0;
  r->c.stick_blocked = *stuck_slot < 0.0 && step < -*stuck_slot - 1.0 + STICK_RETRY;
  // a particle immobilised without a contact record (set in a deck, or history lost with a
  // re-created wall) is held by its contacts as it touches them now
  const double *s = state->vector_atom;
  if (fresh && !r->c.stuck && s[i] == IMMOBILISED && (j < 0 || s[j] == IMMOBILISED)) {
    r->c.stuck = true;
    *stuck_slot = 1.0;
  }
}

ParticleStep FixFiltrationState::particleStep(int i) const
{
  ParticleStep p;
  p.tag = atom->tag[i];
  p.type = atom->type[i];
  p.mass = atom->rmass[i];
  for (int d = 0; d < 3; ++d) p.v[d] = atom->v[i][d];
  p.held_before = state->vector_atom[i] == IMMOBILISED;
  p.captured_by = static_cast<int>(capturedBy->vector_atom[i]);
  const double zero[3] = {0, 0, 0};
  const StepRelaxation s =
      drag ? drag->freeStep(i, update->dt) : relaxStep(atom->v[i], zero, atom->f[i], p.mass, 0.0, update->dt);
  for (int d = 0; d < 3; ++d) p.A[d] = s.v[d];
  p.W = s.W;
  p.decay = s.decay();
  return p;
}

void FixFiltrationState::solveContacts()
{
  if (solved_this_step) return;
  solved_this_step = true;
  const int nlocal = atom->nlocal;
  auto localOf = [&](std::int64_t tag) {
    const int m = atom->map(static_cast<int>(tag));
    return (m >= 0 && m < nlocal) ? m : -1;
  };

  // canonical contacts: pairs i < j, walls of a particle in a fixed order, one record per pair
  for (Registered &r : registered)
    if (r.c.j >= 0 && r.c.j < r.c.i) {
      std::swap(r.c.i, r.c.j);
      std::swap(r.local_i, r.local_j);
      for (int d = 0; d < 3; ++d) r.c.n[d] = -r.c.n[d];
    }
  std::stable_sort(registered.begin(), registered.end(), [](const Registered &x, const Registered &y) {
    if (x.c.i != y.c.i) return x.c.i < y.c.i;
    if (x.c.j != y.c.j) return x.c.j < y.c.j;
    return x.c.j < 0 && wallOrderLess(x.c, y.c);
  });
  std::vector<Registered> own;
  own.reserve(registered.size());
  for (Registered &r : registered) {
    if (!own.empty() && own.back().c.i == r.c.i && own.back().c.j == r.c.j) {
      if (r.c.j >= 0) {  // the same pair seen twice on this rank (periodic images)
        own.back().lambda_slot[1] = r.lambda_slot[0];
        own.back().stuck_slot[1] = r.stuck_slot[0];
        continue;
      }
      r.c.order = own.back().c.order + 1;
    }
    own.push_back(r);
  }

  // the particles: this rank's in the contacts
  ++solves;
  if (static_cast<int>(stamp.size()) < nlocal) {
    stamp.resize(nlocal, 0);
    slot.resize(nlocal, 0);
  }
  auto inContact = [&](int m) { return stamp[m] == solves; };
  particles.clear();
  for (const Registered &r : own)
    for (std::int64_t tag : {r.c.i, r.c.j}) {
      if (tag < 0) continue;
      const int m = localOf(tag);
      if (m < 0 || inContact(m)) continue;
      stamp[m] = solves;
      particles.push_back(particleStep(m));
    }
  if (comm->nprocs > 1) {
    gatherShared(particles, own);
  } else {
    contacts.clear();
    for (const Registered &r : own) contacts.push_back(r.c);
  }
  std::sort(particles.begin(), particles.end(),
            [](const ParticleStep &a, const ParticleStep &b) { return a.tag < b.tag; });
  // on one rank every particle is local: index hints for the solver, no search by tag
  if (comm->nprocs == 1) {
    for (size_t p = 0; p < particles.size(); ++p) slot[localOf(particles[p].tag)] = static_cast<int>(p) + 1;
    for (ContactStep &c : contacts) {
      c.pi = slot[localOf(c.i)] - 1;
      c.pj = c.j >= 0 ? slot[localOf(c.j)] - 1 : -1;
    }
  }
  if (comm->nprocs > 1) std::sort(contacts.begin(), contacts.end(), keyLess);

  solver.solve(particles, contacts, results);
  // forces and states of this rank's particles
  double **f = atom->f, **Fc = contactForce->array_atom;
  double *s = state->vector_atom, *by = capturedBy->vector_atom;
  bool changed = false;  // a state changed on this rank (ghosts to update)
  for (size_t p = 0; p < particles.size(); ++p) {
    const int m = localOf(particles[p].tag);
    if (m < 0) continue;
    for (int d = 0; d < 3; ++d) {
      Fc[m][d] = particles[p].W * (results[p].v[d] - particles[p].A[d]);
      f[m][d] += Fc[m][d];
    }
    const double before = s[m];
    s[m] = results[p].state;
    changed = changed || s[m] != before;
    heldLocal += (s[m] == IMMOBILISED) - (before == IMMOBILISED);
    by[m] = results[p].captured_by;
  }
  // Particles out of contact: no contact force, and one that glided has left the wall (an
  // immobilised particle that touches nothing, pinned by a deck, stays held). Only the last
  // solve's particles can need it while the local atoms keep their numbers; after a
  // re-neighbouring (atoms exchanged, removed, sorted) every atom is swept.
  auto release = [&](int i) {
    if (i >= nlocal || inContact(i) || !(atom->mask[i] & groupbit)) return;
    double *F = Fc[i];
    if (F[0] != 0.0 || F[1] != 0.0 || F[2] != 0.0) F[0] = F[1] = F[2] = 0.0;  // read-mostly sweep
    if (s[i] == GLIDING) {
      s[i] = MOBILE;
      changed = true;
    }
  };
  if (neighbor->lastcall != sweptAtBuild) {
    heldLocal = 0;  // recounted in the same pass
    for (int i = 0; i < nlocal; ++i) {
      release(i);
      heldLocal += (atom->mask[i] & groupbit) && s[i] == IMMOBILISED;
    }
    sweptAtBuild = neighbor->lastcall;
  } else {
    for (int i : touched) release(i);
  }
  touched.clear();
  for (const ParticleStep &p : particles) {
    const int m = localOf(p.tag);
    if (m >= 0) touched.push_back(m);
  }
  if (changed) ghostsCurrent = false;
  // contact histories (one rank: the contacts are this rank's own, in the same order)
  const bool same_order = comm->nprocs == 1;
  for (size_t k = 0; k < own.size(); ++k) {
    const Registered &r = own[k];
    auto it = same_order ? contacts.begin() + k : std::lower_bound(contacts.begin(), contacts.end(), r.c, keyLess);
    if (it == contacts.end() || !sameKey(*it, r.c)) continue;
    const double step = static_cast<double>(update->ntimestep);
    for (int k = 0; k < 2; ++k) {
      if (r.stuck_slot[k])
        *r.stuck_slot[k] = it->stuck ? 1.0
            : it->stick_failed       ? -(step + 1.0)
            : it->stick_blocked      ? *r.stuck_slot[k]
                                     : 0.0;
      if (r.lambda_slot[k]) *r.lambda_slot[k] = it->lambda;
    }
  }
}

void FixFiltrationState::pre_final_integrate()
{
  if (!drag) solveContacts();  // with drag: called by fix filtration/drag first
  holdAll();
  // the ghosts' states: on one rank sent only if one changed (periodic images); on several the
  // exchange is collective and another rank's change is not known here, so always
  if (ghostsRead && (comm->nprocs > 1 || !ghostsCurrent)) state->do_forward_comm();
  ghostsCurrent = true;
}

double FixFiltrationState::compute_vector(int n)
{
  const int nt = atom->ntypes;
  if (n >= 3 + nt) {  // solver statistics, summed over ranks
    const SolverStats &st = solver.stats();
    const long v[4] = {st.components, st.unconverged, st.releases, st.breaks};
    double local = static_cast<double>(v[n - 3 - nt]), total = 0.0;
    MPI_Allreduce(&local, &total, 1, MPI_DOUBLE, MPI_SUM, world);
    return total;
  }
  const double *s = state->vector_atom, *by = capturedBy->vector_atom;
  double local = 0.0, total = 0.0;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (n < 3)
      local += static_cast<int>(s[i]) == n ? 1.0 : 0.0;
    else
      local += (s[i] == IMMOBILISED && static_cast<int>(by[i]) == n - 2) ? 1.0 : 0.0;
  }
  MPI_Allreduce(&local, &total, 1, MPI_DOUBLE, MPI_SUM, world);
  return total;
}
