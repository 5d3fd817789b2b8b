/* Impulse-based normal contact: impacts act as impulse-averaged forces over one step.

   Paper Eq. 14-16 (wall) and Eq. 19-20 (pair): on an approaching contact (v_n < 0, v_n the normal
   relative velocity, positive when separating) the normal relative velocity is reversed with
   elasticity E,
       v_n' = -E v_n,     F_n = m_eff (1 + E) (-v_n) / dt,
   with m_eff = m_a m_b/(m_a + m_b) for a pair and m_eff = m for a wall. There is no contact spring,
   so the time step is set by particle motion, not by contact stiffness.

   Overlap: a contact is first seen with the overlap d0 accumulated during the step in which it
   closed. That overlap is kept (pushing it out would act like elasticity), but any growth beyond it,
   from forces pressing a resting particle on, is pushed back within one step:
       v_target = max(-E v_n, 0) + (d - d0)/dt   if d > d0 (d0 kept in the contact history),
       F_n = max(0, m_eff (v_target - v_n) / dt).
   Resting contacts therefore keep the overlap of first touch and never sink.

   A hit on an immobilised particle (fix filtration/state) acts like a wall impact (paper 2.4):
   m_eff is the mobile partner's mass; the equal and opposite force on the immobilised one is
   what may blow it off (fix filtration/state compares it with F_stick).

   Parameters (property/global, per material pair):
       fix m1 all property/global elasticity peratomtypepair 2 0.0 0.0 0.0 0.0  (model_properties.h)
   Example:
       pair_style gran model impulse tangential off
       fix wall all wall/gran model impulse tangential off primitive type 2 zcylinder 5e-6 0 0
*/
#ifdef NORMAL_MODEL
NORMAL_MODEL(IMPULSE, impulse, 40)
#else
#ifndef FILTRATION_NORMAL_MODEL_IMPULSE_H
#define FILTRATION_NORMAL_MODEL_IMPULSE_H

#include <algorithm>
#include "contact_models.h"
#include "normal_model_base.h"
#include "update.h"
#include "atom.h"
#include "fix_property_atom.h"
#include "modify.h"
#include "model_properties.h"
#include "particle_state.h"

namespace LIGGGHTS {
namespace ContactModels {

template<>
class NormalModel<IMPULSE> : public NormalModelBase
{
public:
  NormalModel(LAMMPS *lmp, IContactHistorySetup *hsetup, class ContactModelBase *c)
    : NormalModelBase(lmp, hsetup, c), elasticity(NULL), state(NULL), history_offset(-1)
  {
    history_offset = hsetup->add_history_value("impulse_first_overlap", "0");
  }

  void registerSettings(Settings &) {}
  void postSettings(IContactHistorySetup *, ContactModelBase *) {}

  void connectToProperties(PropertyRegistry &registry)
  {
    registry.registerProperty("elasticity", &Filtration::createElasticity);
    registry.connect("elasticity", elasticity, "model impulse");
    // optional: without fix filtration/state there are no immobilised particles
    state = static_cast<FixPropertyAtom *>(modify->find_fix_property(
        Filtration::STATE_PROPERTY, "property/atom", "scalar", 0, 0, "model impulse", false));
  }

  double effectiveMass(const SurfacesIntersectData &sidata) const
  {
    if (sidata.is_wall || !state) return sidata.meff;
    const bool i_held = state->vector_atom[sidata.i] == Filtration::IMMOBILISED;
    const bool j_held = state->vector_atom[sidata.j] == Filtration::IMMOBILISED;
    if (i_held == j_held) return sidata.meff;
    return i_held ? atom->rmass[sidata.j] : atom->rmass[sidata.i];
  }

  bool bothHeld(const SurfacesIntersectData &sidata) const
  {
    return state && state->vector_atom[sidata.i] == Filtration::IMMOBILISED
        && state->vector_atom[sidata.j] == Filtration::IMMOBILISED;
  }

  double stressStrainExponent() { return 1.0; }

  void surfacesIntersect(SurfacesIntersectData &sidata, ForceData &i_forces, ForceData &j_forces)
  {
    if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_NORMAL_MODEL;
    const double dt = update->dt;
    const double E = elasticity[sidata.itype][sidata.jtype];
    double &first_overlap = sidata.contact_history[history_offset];
    // A fresh contact has zero history; a real overlap is always > 0 here.
    if (first_overlap <= 0.0 && sidata.computeflag && sidata.shearupdate)
      first_overlap = sidata.deltan;
    // Two immobilised particles exert nothing on each other (both are held, paper 2.4): an
    // overlap push-back between them would be counted against F_stick as a blow-off force.
    if (!sidata.is_wall && bothHeld(sidata)) {
      if (sidata.computeflag && sidata.shearupdate) first_overlap = sidata.deltan;
      sidata.Fn = 0.0;
      sidata.kn = sidata.kt = sidata.gamman = sidata.gammat = 0.0;
      return;
    }
    const double d0 = first_overlap > 0.0 ? first_overlap : sidata.deltan;

    const double vn = sidata.vn;                        // < 0: approaching
    const double v_target = std::max(-E * vn, 0.0) + std::max(sidata.deltan - d0, 0.0) / dt;
    const double Fn = std::max(0.0, effectiveMass(sidata) * (v_target - vn) / dt);

    sidata.Fn = Fn;
    sidata.kn = sidata.kt = 0.0;
    sidata.gamman = sidata.gammat = 0.0;
    const double Fa = sidata.is_wall ? Fn * sidata.area_ratio : Fn;
    for (int k = 0; k < 3; ++k) {
      i_forces.delta_F[k] += Fa * sidata.en[k];
      if (!sidata.is_wall) j_forces.delta_F[k] -= Fa * sidata.en[k];
    }
  }

  void surfacesClose(SurfacesCloseData &, ForceData &, ForceData &) {}
  void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
  void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}

private:
  double **elasticity;
  FixPropertyAtom *state;
  int history_offset;
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif
#endif
