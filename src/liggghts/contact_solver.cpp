#include "contact_solver.h"

#include <algorithm>
#include <numeric>

#include "contact_keys.h"
#include "contact_set.h"

namespace Filtration {

using namespace ContactSetTools;

void ContactSolver::canonicalise(std::vector<ContactStep> &contacts)
{
  for (ContactStep &c : contacts) {
    if (c.j >= 0 && c.j < c.i) {
      std::swap(c.i, c.j);
      for (int d = 0; d < 3; ++d) {
        c.n[d] = -c.n[d];
        c.T[d] = -c.T[d];
      }
    }
  }
  std::stable_sort(contacts.begin(), contacts.end(), keyLess);
}

void ContactSolver::solve(const std::vector<ParticleStep> &particles, std::vector<ContactStep> &contacts,
                          std::vector<ParticleResult> &results)
{
  const int np = static_cast<int>(particles.size()), nc = static_cast<int>(contacts.size());
  results.assign(np, ParticleResult());
  auto indexOf = [&](std::int64_t tag) {
    auto it = std::lower_bound(particles.begin(), particles.end(), tag,
                               [](const ParticleStep &p, std::int64_t t) { return p.tag < t; });
    return (it != particles.end() && it->tag == tag) ? static_cast<int>(it - particles.begin()) : -1;
  };
  std::vector<int> index_i(nc), index_j(nc), parent(np);
  std::iota(parent.begin(), parent.end(), 0);
  for (int k = 0; k < nc; ++k) {
    const ContactStep &c = contacts[k];
    index_i[k] = c.pi >= 0 ? c.pi : indexOf(c.i);
    index_j[k] = c.j < 0 ? -1 : c.pj >= 0 ? c.pj : indexOf(c.j);
    if (contacts[k].j >= 0 && index_j[k] < 0) index_i[k] = -1;  // a partner not given: no contact
    if (index_i[k] >= 0 && index_j[k] >= 0) unite(parent, index_i[k], index_j[k]);
  }
  // connected sets: members in tag order, contacts in canonical order
  std::vector<int> set_of(np, -1), roots;
  std::vector<std::vector<int>> members, set_contacts;
  for (int p = 0; p < np; ++p) {
    const int r = findRoot(parent, p);
    if (set_of[r] < 0) {
      set_of[r] = static_cast<int>(members.size());
      members.emplace_back();
      set_contacts.emplace_back();
    }
    set_of[p] = set_of[r];
    members[set_of[p]].push_back(p);
  }
  for (int k = 0; k < nc; ++k)
    if (index_i[k] >= 0) set_contacts[set_of[index_i[k]]].push_back(k);
  for (size_t s = 0; s < members.size(); ++s)
    solveSet(particles, contacts, members[s], set_contacts[s], index_i, index_j, results);
}

void ContactSolver::solveSet(const std::vector<ParticleStep> &particles, std::vector<ContactStep> &contacts,
                             const std::vector<int> &members, const std::vector<int> &set_contacts,
                             const std::vector<int> &index_i, const std::vector<int> &index_j,
                             std::vector<ParticleResult> &results)
{
  const SolverStats before = stats_;
  ++stats_.components;
  SetSolve(*this, particles, contacts, members, set_contacts, index_i, index_j).run(results);
  // a set shared between ranks is solved by each of them: only the owner of its lowest tag
  // (members[0], particles being sorted by tag) counts it, so the sums over ranks are 1 rank's
  if (!particles[members[0]].reports) stats_ = before;
}

}  // namespace Filtration
