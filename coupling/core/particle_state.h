/* Per-particle filtration data: the names of the per-atom properties the plugin's fixes own and
   the coupling layer reads and writes (decks and dumps read them as f_<name>, vector components as
   f_<name>[k]); one place for every name.

   Owned by fix filtration/state:
     filtrationState        MOBILE 0, GLIDING 1 (touching a fibre-model wall), IMMOBILISED 2 (held)
     filtrationCapturedBy   atom type of the surface (wall or particle) that immobilised it, 0 if none
     filtrationContactForce the contact force of the last step [N] (docs/contact_model.md): kept
                            for the first half step after a run's set-up, which recomputes forces
   Owned by fix filtration/drag ... flow coupled (the coupling layer's side of the particles):
     filtrationFluidVelocity    the fluid velocity sampled for the particle [m/s]
     filtrationFluidForce       other fluid force on it (auxiliary-point pressure) [N]
     filtrationFluidImpulse     the drag and fluid-force impulse since the coupling last took it [N s]
     filtrationCouplingCell     the rank and cell that sampled it (travels with it between ranks)
*/
#ifndef FILTRATION_PARTICLE_STATE_H
#define FILTRATION_PARTICLE_STATE_H

namespace Filtration {

enum ParticleState { MOBILE = 0, GLIDING = 1, IMMOBILISED = 2 };

constexpr const char *STATE_PROPERTY = "filtrationState";
constexpr const char *CAPTURED_BY_PROPERTY = "filtrationCapturedBy";
constexpr const char *CONTACT_FORCE_PROPERTY = "filtrationContactForce";
constexpr const char *FLUID_VELOCITY_PROPERTY = "filtrationFluidVelocity";
constexpr const char *FLUID_FORCE_PROPERTY = "filtrationFluidForce";
constexpr const char *FLUID_IMPULSE_PROPERTY = "filtrationFluidImpulse";
// the fluid impulse of a particle created since the last run (no half kick yet): as a value no
// impulse reaches, so fix filtration/drag can tell the particles inserted within a run
constexpr double FLUID_IMPULSE_UNSET = 1e300;
constexpr const char *FLUID_IMPULSE_UNSET_TEXT = "1e300";
constexpr const char *COUPLING_CELL_PROPERTY = "filtrationCouplingCell";

}  // namespace Filtration

#endif
