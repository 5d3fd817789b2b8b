/* Per-particle filtration data shared by the plugin's contact models and fixes.

   All are per-atom properties owned by fix filtration/state (decks and dumps read them as
   f_<name>, vector components as f_<name>[k]):
     filtrationState      MOBILE 0, GLIDING 1, IMMOBILISED 2
     filtrationCapturedBy atom type of the surface (wall or particle) that immobilised it, 0 if none
     filtrationContact    the fibre/wall contact of this step, written by cohesion model fibre:
                          [0..2] n_w, unit normal pointing into the wall; [3] normal force the
                          contact applied; [4] eta_fp; [5] F_stick; [6] wall type (0: no contact)
*/
#ifndef FILTRATION_PARTICLE_STATE_H
#define FILTRATION_PARTICLE_STATE_H

namespace Filtration {

enum ParticleState { MOBILE = 0, GLIDING = 1, IMMOBILISED = 2 };

constexpr const char *STATE_PROPERTY = "filtrationState";
// drag coefficient beta = 3 pi mu d phi(Re) [kg/s] of each particle, written by fix filtration/drag
constexpr const char *DRAG_COEFFICIENT_PROPERTY = "filtrationDragCoefficient";
constexpr const char *CAPTURED_BY_PROPERTY = "filtrationCapturedBy";
constexpr const char *CONTACT_PROPERTY = "filtrationContact";

enum ContactSlot { C_NX = 0, C_NY, C_NZ, C_FN, C_ETA, C_FSTICK, C_WALLTYPE, C_SIZE };

}  // namespace Filtration

#endif
