/* fix ID group filtration/state

   Owns the per-atom state "filtrationState" (MOBILE 0, GLIDING 1, IMMOBILISED 2; see
   particle_state.h), readable in decks and dumps as f_filtrationState. Contact models of the
   plugin set it; this fix enforces it after the step is integrated: an immobilised particle has
   u_p = 0 and all forces on it cancelled (paper Eq. 18), so it stays in place while it keeps
   interacting with others.

   Global vector (thermo, variables: f_ID[1..3]): number of mobile, gliding, immobilised particles.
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
  void end_of_step();
  double compute_vector(int n);

private:
  class FixPropertyAtom *state;
};

}  // namespace LAMMPS_NS

#endif
