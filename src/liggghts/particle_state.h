/* Per-particle filtration state, shared by the contact models and fixes of the plugin.

   Stored as the per-atom scalar "filtrationState" (a fix property/atom owned by fix
   filtration/state), so decks and dumps can read it as f_filtrationState.
*/
#ifndef FILTRATION_PARTICLE_STATE_H
#define FILTRATION_PARTICLE_STATE_H

namespace Filtration {

enum ParticleState { MOBILE = 0, GLIDING = 1, IMMOBILISED = 2 };

// Name of the per-atom property holding the state.
constexpr const char *STATE_PROPERTY = "filtrationState";

}  // namespace Filtration

#endif
