/* Per-particle filtration data shared by the plugin's contact models and fixes.

   All are per-atom properties owned by fix filtration/state (decks and dumps read them as
   f_<name>, vector components as f_<name>[k]):
     filtrationState        MOBILE 0, GLIDING 1 (touching a fibre-model wall), IMMOBILISED 2 (held)
     filtrationCapturedBy   atom type of the surface (wall or particle) that immobilised it, 0 if none
     filtrationContactForce the contact force of the last step [N] (docs/contact_model.md): kept
                            for the first half step after a run's set-up, which recomputes forces
*/
#ifndef FILTRATION_PARTICLE_STATE_H
#define FILTRATION_PARTICLE_STATE_H

namespace Filtration {

enum ParticleState { MOBILE = 0, GLIDING = 1, IMMOBILISED = 2 };

constexpr const char *STATE_PROPERTY = "filtrationState";
constexpr const char *CAPTURED_BY_PROPERTY = "filtrationCapturedBy";
constexpr const char *CONTACT_FORCE_PROPERTY = "filtrationContactForce";

}  // namespace Filtration

#endif
