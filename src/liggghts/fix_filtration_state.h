/* fix ID group filtration/state

   The particle-surface model of the paper (docs/contact_model.md): owns the per-atom filtration
   data (particle_state.h) and solves the step's contact forces (contact_solver.h).

   During the force computation the plugin's contact models register each contact here (model
   impulse: the normal impulse, Eq. 14-16 and 19-20; cohesion fibre: glide friction, Eq. 17,
   immobilisation, Eq. 18, sticking barrier and blow-off; cohesion capture: capture on touch).
   Once every other force of the step is known (pre_final_integrate; with fix filtration/drag
   from inside it, before the drag's half kick), the contact forces are solved for the velocity
   the step's exact drag update produces and added to the particles' forces. Immobilised
   particles are held at rest; one that touches nothing (set immobilised in a deck: a pinned
   deposit) stays held.

   Contacts that join particles owned by different MPI ranks are gathered and solved on every
   rank in the same order, so results do not depend on the decomposition.

   Global vector (f_ID[k]): [1] mobile, [2] gliding, [3] immobilised, [3 + t] immobilised by a
   surface of atom type t (t = 1..ntypes); then [4 + ntypes] connected contact sets solved,
   [5 + ntypes] sets whose iteration did not converge, [6 + ntypes] blow-offs (stuck wall contacts
   released), [7 + ntypes] bonds broken: all since the fix was defined.
*/
#ifndef FILTRATION_FIX_STATE_H
#define FILTRATION_FIX_STATE_H

#include <vector>
#include "contact_solver.h"
#include "fix.h"

namespace LAMMPS_NS {

class FixFiltrationState : public Fix
{
public:
  FixFiltrationState(class LAMMPS *lmp, int narg, char **arg);
  void post_create();
  int setmask();
  void init();
  void setup(int vflag);
  void setup_pre_force(int vflag);
  void pre_force(int vflag);
  void pre_initial_integrate();
  void pre_final_integrate();
  double compute_vector(int n);

  // --- registration by the contact models, during the force computation ---------------------
  // model impulse: contact of local atom i with atom j (j < 0: a wall of atom type jtype);
  // en points from the partner to i; lambda_slot: the contact history's normal force
  void addContact(int i, int j, int jtype, const double *en, double push_out, double elasticity, double *lambda_slot);
  // cohesion model fibre or capture, on the same contact (after its normal model); a contact a
  // spring normal model (hertz, hooke) computed is added here with its normal force
  void setCohesion(int i, int j, int jtype, const double *en, int kind, double friction, double sticking,
                   double adhesion, double *stuck_slot, double *seen_slot, double spring_normal_force);

  // The step's contact forces, added to atom->f; called once per step before the drag half kick.
  void solveContacts();
  //- immobilised particles on this rank (0: no per-particle state test needed in a half kick)
  int heldOnRank() const { return heldLocal; }

private:
  struct Registered
  {
    Filtration::ContactStep c;
    int local_i = -1, local_j = -1;
    double *lambda_slot[2] = {nullptr, nullptr};
    double *stuck_slot[2] = {nullptr, nullptr};
  };
  class FixPropertyAtom *state = nullptr, *capturedBy = nullptr, *contactForce = nullptr;
  class FixFiltrationDrag *drag = nullptr;
  std::vector<Registered> registered;
  bool solved_this_step = false;
  Filtration::ContactSolver solver;
  // work arrays, kept between steps
  std::vector<Filtration::ParticleStep> particles;
  std::vector<Filtration::ContactStep> contacts;
  std::vector<Filtration::ParticleResult> results;
  // in contact at solve number `solves` when stamp[m] == solves (slot[m]: its index + 1), so no
  // per-step clearing of an nlocal array
  std::vector<long> stamp;
  std::vector<int> slot;
  long solves = 0;
  // local atoms in contact at the last solve: the only ones whose contact force or gliding state
  // can need resetting, while no re-neighbouring (exchange, sorting) has renumbered the atoms
  std::vector<int> touched;
  bigint sweptAtBuild = -1;    // neighbor->lastcall of the last sweep over every atom
  int heldLocal = 0;           // immobilised local atoms (the holds skip the loop at 0)
  bool ghostsCurrent = false;  // ghost states sent since the last change
  bool ghostsRead = true;      // a pair style reads the ghosts' states (init)
  void countHeld();
  void holdAll();

  class FixPropertyAtom *property(const char *name, const char *kind, int ncomponents);
  void hold(int i);
  Filtration::ParticleStep particleStep(int i) const;
  void gatherShared(std::vector<Filtration::ParticleStep> &own_particles, std::vector<Registered> &own);
};

}  // namespace LAMMPS_NS

#endif
