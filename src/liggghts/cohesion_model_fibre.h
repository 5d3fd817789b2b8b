/* Fibre adhesion (paper section 2.3): glide friction, immobilisation, sticking barrier, blow-off.

   On a wall or fibre contact this model records, per particle and step, the contact normal n_w
   (into the wall), the normal force the contact applied, eta_fp, F_stick and the wall type in
   the per-atom property filtrationContact. fix filtration/state then acts on the complete force
   of the step (drag and every other force included), which a contact model cannot see:
     glide (Eq. 17):   F_f = -N (eta_fp u_t/|u_t| + n_w),  N = F_ext . n_w > 0 the pressing force
                       (the n_w part is the normal reaction, supplied by the normal model)
     stop (Eq. 18):    if the friction impulse of the step would stop the glide: u_p = 0 and all forces
                       cancelled: IMMOBILISED
     barrier:          an immobilised particle is released (GLIDING) only when the tangential
                       external force exceeds F_stick: by the fluid or by another particle's hit.
   Immobilised particles stay in the simulation; the impulse normal model treats a hit on one
   like a wall impact (paper 2.4).

   Parameters (model_properties.h): fibreFriction, stickingForce (peratomtypepair).
   Requires: fix ID all filtration/state.  Wall contacts only (particle pairs: no effect).
   Example:
       fix fibre all wall/gran model impulse tangential off cohesion fibre &
           primitive type 2 zcylinder 5e-6 0 0
*/
#ifdef COHESION_MODEL
COHESION_MODEL(COHESION_FIBRE, fibre, 41)
#else
#ifndef FILTRATION_COHESION_MODEL_FIBRE_H
#define FILTRATION_COHESION_MODEL_FIBRE_H

#include "contact_models.h"
#include "cohesion_model_base.h"
#include "fix_property_atom.h"
#include "modify.h"
#include "model_properties.h"
#include "particle_state.h"

namespace LIGGGHTS {
namespace ContactModels {

template<>
class CohesionModel<COHESION_FIBRE> : public CohesionModelBase
{
public:
  CohesionModel(LAMMPS *lmp, IContactHistorySetup *hsetup, class ContactModelBase *c)
    : CohesionModelBase(lmp, hsetup, c), friction(NULL), sticking(NULL), contact(NULL) {}

  void registerSettings(Settings &) {}
  void postSettings(IContactHistorySetup *, ContactModelBase *) {}

  void connectToProperties(PropertyRegistry &registry)
  {
    registry.registerProperty("fibreFriction", &Filtration::createFibreFriction);
    registry.registerProperty("stickingForce", &Filtration::createStickingForce);
    registry.connect("fibreFriction", friction, "cohesion model fibre");
    registry.connect("stickingForce", sticking, "cohesion model fibre");
    contact = static_cast<FixPropertyAtom *>(modify->find_fix_property(
        Filtration::CONTACT_PROPERTY, "property/atom", "vector", Filtration::C_SIZE, 0, "cohesion model fibre"));
  }

  void surfacesIntersect(SurfacesIntersectData &sidata, ForceData &, ForceData &)
  {
    if (!sidata.is_wall || !sidata.computeflag) return;
    double *rec = contact->array_atom[sidata.i];
    for (int k = 0; k < 3; ++k) rec[Filtration::C_NX + k] = -sidata.en[k];
    rec[Filtration::C_FN] = sidata.Fn * sidata.area_ratio;
    rec[Filtration::C_ETA] = friction[sidata.itype][sidata.jtype];
    rec[Filtration::C_FSTICK] = sticking[sidata.itype][sidata.jtype];
    rec[Filtration::C_WALLTYPE] = sidata.jtype;
  }

  void endSurfacesIntersect(SurfacesIntersectData &, ForceData &, ForceData &) {}
  void surfacesClose(SurfacesCloseData &, ForceData &, ForceData &) {}
  void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
  void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}

private:
  double **friction;
  double **sticking;
  FixPropertyAtom *contact;
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif
#endif
