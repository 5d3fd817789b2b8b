/* fix ID group filtration/state

   Owns the per-atom filtration data (particle_state.h): filtrationState (MOBILE 0, GLIDING 1,
   IMMOBILISED 2), filtrationCapturedBy (type of the surface that immobilised the particle) and
   filtrationContact (this step's fibre contact, written by cohesion model fibre).

   Acts after all forces of a step are known (pre_final_integrate), so drag and every other fix's
   force count, whatever the order of fixes in the deck:
     - an immobilised particle is held: u_p = 0, all forces cancelled (paper Eq. 18), unless it
       touches a fibre-model wall and the tangential external force exceeds F_stick (blow-off);
     - a particle pressed on a fibre-model wall glides with friction -eta N u_t/|u_t| (Eq. 17) and
       is immobilised when the friction impulse of the step would stop its glide (Eq. 18).

   Global vector (f_ID[k]): [1] mobile, [2] gliding, [3] immobilised, [3 + t] immobilised by a
   surface of atom type t (t = 1..ntypes): the capture count per wall or fibre type.
*/
#ifndef FILTRATION_FIX_STATE_H
#define FILTRATION_FIX_STATE_H

#include "fix.h"

namespace LAMMPS_NS {

class FixFiltrationState : public Fix
{
public:
  FixFiltrationState(class LAMMPS *lmp, int narg, char **arg);
  void post_create();
  int setmask();
  void init();
  void pre_initial_integrate();
  void post_integrate();
  void pre_force(int);
  void setup_pre_force(int);
  void pre_final_integrate();
  double compute_vector(int n);

private:
  class FixPropertyAtom *state, *capturedBy, *contact;
  class FixPropertyAtom *dragCoefficient = nullptr;   // fix filtration/drag's beta, if any
  class FixPropertyAtom *property(const char *name, const char *kind, int ncomponents);
  void hold(int i);
  void applyFibreContact(int i);
};

}  // namespace LAMMPS_NS

#endif
