/* Contact forces of one DEM step, solved for the velocity the step's exact drag update produces
   (docs/contact_model.md). No LIGGGHTS header: fix filtration/state fills the arrays.

   Each particle enters with the free post-step velocity A (its exact exponential drag update over
   the step with every non-contact force, no contact force) and its step resistance W: a constant
   force F over the step changes the post-step velocity by F / W, with
       W = m / (tau (1 - exp(-dt/tau)))    ( -> m/dt for dt << tau, -> beta for dt >> tau ).
   Contact forces are found so that the post-step velocities v' = A + F/W satisfy the contacts:
     normal (walls Eq. 14-16, pairs Eq. 19-20): approach speed u' <= t, the rebound target
         t = min(A_u - (1 + E) max(u0, 0) e, -push_out)        (impulse at the step's start, then
         the step's relaxation; e = exp(-dt/tau): E u0 in the inertial limit, no rebound overdamped),
         force lambda >= -F_adh, complementary;
     glide friction (Eq. 17): |T| <= eta N, N = lambda + F_adh (pressing force plus adhesion),
         opposite to the post-step glide velocity when it slides;
     immobilisation (Eq. 18): a contact whose friction holds the glide at zero (stick regime) becomes
         stuck; a stuck contact holds in all directions until its tangential load exceeds
         max(F_stick, eta N) or its tension exceeds F_adh + F_stick (blow-off).
   Particles joined by stuck pair contacts (bonds) move as one rigid body (translation); a body with
   a stuck wall contact is held (immobilised) and passes the loads of all members through its bonds
   to the walls; a bond breaks where its load exceeds the pair barrier.
   Two mobile particles only collide; friction and sticking act on walls of the fibre model and on
   contacts with a held body. Pair forces are equal and opposite: momentum is conserved exactly.
   The solve is per connected set of contacts, in the order of the particles' tags, so results do
   not depend on how particles are spread over MPI ranks.
*/
#ifndef FILTRATION_CONTACT_SOLVER_H
#define FILTRATION_CONTACT_SOLVER_H

#include <cstdint>
#include <vector>

namespace Filtration {

enum ContactKind : int {
  FRICTIONLESS = 0,  // impulse only (side walls; pairs without a cohesion model)
  FIBRE = 1,         // glide friction, immobilisation, sticking barrier, blow-off (cohesion fibre)
  CAPTURE = 2        // stuck at first touch, never released (cohesion capture)
};

struct ParticleStep
{
  std::int64_t tag = 0;
  int type = 0;
  double v[3] = {0, 0, 0};  // velocity at the start of the step
  double A[3] = {0, 0, 0};  // free post-step velocity
  double W = 0.0;           // step resistance [kg/s]: post-step velocity = A + F / W
  double mass = 0.0;
  double decay = 1.0;        // exp(-dt/tau): part of a velocity change at the start left at the end
  bool held_before = false;  // immobilised at the start of the step
  int captured_by = 0;       // type of the surface that immobilised it (kept while it stays held)
  bool reports = true;       // this rank counts the statistics of a set whose lowest tag this is (false:
                             // a particle of a set shared between ranks that another rank owns)
};

struct ContactStep
{
  std::int64_t i = 0;       // particle tag
  std::int64_t j = -1;      // partner tag; < 0: a wall
  int partner_type = 0;     // atom type of the wall or of particle j
  int order = 0;            // registration order among i's wall contacts (deterministic order)
  int pi = -1, pj = -1;     // indices of i and j in the particle array if known (else by tag)
  double n[3] = {0, 0, 0};  // unit normal from i towards the partner
  double push_out = 0.0;    // overlap grown beyond the first touch's, over dt [m/s]
  double elasticity = 0.0, friction = 0.0, sticking = 0.0, adhesion = 0.0;
  int kind = FRICTIONLESS;
  bool fixed_normal = false;  // the normal force is a spring's (hertz, hooke): no normal row
  double normal_force = 0.0;  // that spring force
  // carried between steps in the contact history
  bool stuck = false;
  bool stick_blocked = false;  // in: a stick through this contact failed a few steps ago
  bool stick_failed = false;   // out: a stick through it failed in this step (the body, held, was overloaded)
  double lambda = 0.0;         // normal force on i is -lambda n (lambda > 0 pushes i away)
  double T[3] = {0, 0, 0};     // tangential force on i
};

struct ParticleResult
{
  double v[3] = {0, 0, 0};  // post-step velocity
  int state = 0;            // ParticleState (particle_state.h)
  int captured_by = 0;
};

struct SolverStats
{ long components = 0, iterations = 0, unconverged = 0, releases = 0, breaks = 0, stuck = 0; };

class ContactSolver
{
public:
  double tolerance = 1e-10;  // largest change of a contact's relative velocity in a sweep, over
                             // the largest free velocity, at convergence
  int max_iterations = 100;  // sweeps of level 1 for one connected set

  // particles: every particle of the contacts, sorted by tag (unique); contacts: canonical (pairs
  // i < j; sorted by i, j, order). Contacts' stuck/lambda/T are updated in place.
  void solve(const std::vector<ParticleStep> &particles, std::vector<ContactStep> &contacts,
             std::vector<ParticleResult> &results);

  // Canonical order: pairs oriented i < j (normal flipped), sorted by (i, j, order).
  static void canonicalise(std::vector<ContactStep> &contacts);

  const SolverStats &stats() const { return stats_; }
  void resetStats() { stats_ = SolverStats(); }

private:
  struct Body;
  struct Row;
  class SetSolve;  // contact_set.h
  SolverStats stats_;
  void solveSet(const std::vector<ParticleStep> &particles, std::vector<ContactStep> &contacts,
                const std::vector<int> &members, const std::vector<int> &set_contacts, const std::vector<int> &index_i,
                const std::vector<int> &index_j, std::vector<ParticleResult> &results);
};

}  // namespace Filtration

#endif
