/* Capture on touch: a particle touching a surface of this model is immobilised at once.

   This is the single-fibre rule of interception theory (an infinite sticking barrier): the
   first contact marks the particle IMMOBILISED in the per-atom property "filtrationState" (and
   the surface's type in "filtrationCapturedBy"); fix filtration/state then holds it (u_p = 0 and
   all forces cancelled, paper Eq. 18).
   The model adds no force of its own. On a particle pair, a mobile particle touching an
   immobilised one is captured too (deposits grow as agglomerates).

   Requires: fix ID all filtration/state   (defined before the contact model is used)
   Example:
       fix fibre all wall/gran model impulse tangential off cohesion capture &
           primitive type 2 zcylinder 5e-6 0 0
*/
#ifdef COHESION_MODEL
COHESION_MODEL(COHESION_CAPTURE, capture, 40)
#else
#ifndef FILTRATION_COHESION_MODEL_CAPTURE_H
#define FILTRATION_COHESION_MODEL_CAPTURE_H

#include "contact_models.h"
#include "cohesion_model_base.h"
#include "fix_property_atom.h"
#include "atom.h"
#include "modify.h"
#include "particle_state.h"

namespace LIGGGHTS {
namespace ContactModels {

template<>
class CohesionModel<COHESION_CAPTURE> : public CohesionModelBase
{
public:
  CohesionModel(LAMMPS *lmp, IContactHistorySetup *hsetup, class ContactModelBase *c)
    : CohesionModelBase(lmp, hsetup, c), state(NULL), capturedBy(NULL) {}

  void registerSettings(Settings &) {}
  void postSettings(IContactHistorySetup *, ContactModelBase *) {}

  void connectToProperties(PropertyRegistry &)
  {
    // errflag: LIGGGHTS stops with an error naming the property if fix filtration/state is missing
    state = static_cast<FixPropertyAtom *>(modify->find_fix_property(
        Filtration::STATE_PROPERTY, "property/atom", "scalar", 0, 0, "cohesion model capture"));
    capturedBy = static_cast<FixPropertyAtom *>(modify->find_fix_property(
        Filtration::CAPTURED_BY_PROPERTY, "property/atom", "scalar", 0, 0, "cohesion model capture"));
  }

  void capture(int i, int by)
  {
    state->vector_atom[i] = Filtration::IMMOBILISED;
    capturedBy->vector_atom[i] = by;
  }

  void surfacesIntersect(SurfacesIntersectData &sidata, ForceData &, ForceData &)
  {
    if (!sidata.computeflag) return;
    double *s = state->vector_atom;
    if (sidata.is_wall) {
      if (s[sidata.i] != Filtration::IMMOBILISED) capture(sidata.i, sidata.jtype);
    } else {
      // a mobile particle touching a deposit joins it; two mobile particles do not stick
      // (ghost states are forward-communicated by fix filtration/state; each rank marks only
      // the atoms it owns, the owner of a ghost partner sees the same pair itself, newton off)
      const bool i_stuck = s[sidata.i] == Filtration::IMMOBILISED;
      const bool j_stuck = s[sidata.j] == Filtration::IMMOBILISED;
      if (i_stuck == j_stuck) return;
      if (!i_stuck && sidata.i < atom->nlocal) capture(sidata.i, sidata.jtype);
      if (!j_stuck && sidata.j < atom->nlocal) capture(sidata.j, sidata.itype);
    }
  }

  void endSurfacesIntersect(SurfacesIntersectData &, ForceData &, ForceData &) {}
  void surfacesClose(SurfacesCloseData &, ForceData &, ForceData &) {}
  void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
  void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}

private:
  FixPropertyAtom *state;
  FixPropertyAtom *capturedBy;
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif
#endif
