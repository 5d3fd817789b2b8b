// fix filtration/state: contact sets shared between ranks. A connected set of contacts that reaches
// a particle of another rank is solved by every rank from the same gathered particles and
// contacts (packed as doubles), so all ranks find the same forces; sets within a rank stay local.
#include "fix_filtration_state.h"

#include <mpi.h>
#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <vector>
#include "atom.h"
#include "comm.h"
#include "contact_keys.h"

using namespace LAMMPS_NS;
using namespace Filtration;

namespace {

constexpr int PARTICLE_DOUBLES = 14, CONTACT_DOUBLES = 20;

void packParticle(const ParticleStep &p, double *b)
{
  b[0] = static_cast<double>(p.tag);
  b[1] = p.type;
  for (int d = 0; d < 3; ++d) {
    b[2 + d] = p.v[d];
    b[5 + d] = p.A[d];
  }
  b[8] = p.W;
  b[9] = p.mass;
  b[10] = p.decay;
  b[11] = p.held_before ? 1.0 : 0.0;
  b[12] = p.captured_by;
  b[13] = 0.0;
}

ParticleStep unpackParticle(const double *b)
{
  ParticleStep p;
  p.tag = static_cast<std::int64_t>(b[0]);
  p.type = static_cast<int>(b[1]);
  for (int d = 0; d < 3; ++d) {
    p.v[d] = b[2 + d];
    p.A[d] = b[5 + d];
  }
  p.W = b[8];
  p.mass = b[9];
  p.decay = b[10];
  p.held_before = b[11] != 0.0;
  p.captured_by = static_cast<int>(b[12]);
  return p;
}

void packContact(const ContactStep &c, double *b)
{
  b[0] = static_cast<double>(c.i);
  b[1] = static_cast<double>(c.j);
  b[2] = c.partner_type;
  b[3] = c.order;
  for (int d = 0; d < 3; ++d) b[4 + d] = c.n[d];
  b[7] = c.push_out;
  b[8] = c.elasticity;
  b[9] = c.friction;
  b[10] = c.sticking;
  b[11] = c.adhesion;
  b[12] = c.kind;
  b[13] = c.fixed_normal ? 1.0 : 0.0;
  b[14] = c.normal_force;
  b[15] = c.stuck ? 1.0 : 0.0;
  b[16] = c.lambda;
  b[17] = c.stick_blocked ? 1.0 : 0.0;
  b[18] = b[19] = 0.0;
}

ContactStep unpackContact(const double *b)
{
  ContactStep c;
  c.i = static_cast<std::int64_t>(b[0]);
  c.j = static_cast<std::int64_t>(b[1]);
  c.partner_type = static_cast<int>(b[2]);
  c.order = static_cast<int>(b[3]);
  for (int d = 0; d < 3; ++d) c.n[d] = b[4 + d];
  c.push_out = b[7];
  c.elasticity = b[8];
  c.friction = b[9];
  c.sticking = b[10];
  c.adhesion = b[11];
  c.kind = static_cast<int>(b[12]);
  c.fixed_normal = b[13] != 0.0;
  c.normal_force = b[14];
  c.stuck = b[15] != 0.0;
  c.lambda = b[16];
  c.stick_blocked = b[17] != 0.0;
  return c;
}

}  // namespace

// Connected sets of contacts that reach a particle of another rank are solved by every rank
// from the same gathered data; sets within this rank stay local.
void FixFiltrationState::gatherShared(std::vector<ParticleStep> &own_particles, std::vector<Registered> &own)
{
  const int nlocal = atom->nlocal;
  std::unordered_map<std::int64_t, int> node;
  std::vector<int> parent;
  auto nodeOf = [&](std::int64_t tag) {
    auto it = node.find(tag);
    if (it != node.end()) return it->second;
    const int id = static_cast<int>(parent.size());
    node.emplace(tag, id);
    parent.push_back(id);
    return id;
  };
  auto root = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const Registered &r : own) {
    const int a = root(nodeOf(r.c.i));
    if (r.c.j < 0) continue;
    const int b = root(nodeOf(r.c.j));
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  std::vector<char> shared(parent.size(), 0);
  for (const auto &kv : node) {
    const int m = atom->map(static_cast<int>(kv.first));
    if (!(m >= 0 && m < nlocal)) shared[root(kv.second)] = 1;
  }
  std::vector<double> send_p, send_c;
  std::vector<ParticleStep> keep_p;
  for (const ParticleStep &p : own_particles) {
    if (shared[root(node.at(p.tag))]) {
      send_p.resize(send_p.size() + PARTICLE_DOUBLES);
      packParticle(p, &send_p[send_p.size() - PARTICLE_DOUBLES]);
    } else {
      keep_p.push_back(p);
    }
  }
  contacts.clear();
  for (const Registered &r : own) {
    if (shared[root(node.at(r.c.i))]) {
      send_c.resize(send_c.size() + CONTACT_DOUBLES);
      packContact(r.c, &send_c[send_c.size() - CONTACT_DOUBLES]);
    } else {
      contacts.push_back(r.c);
    }
  }
  const int np = comm->nprocs;
  int mine[2] = {static_cast<int>(send_p.size()), static_cast<int>(send_c.size())};
  std::vector<int> counts(2 * np);
  MPI_Allgather(mine, 2, MPI_INT, counts.data(), 2, MPI_INT, world);
  std::vector<int> cp(np), cc(np), dp(np, 0), dc(np, 0);
  for (int r = 0; r < np; ++r) {
    cp[r] = counts[2 * r];
    cc[r] = counts[2 * r + 1];
    if (r > 0) {
      dp[r] = dp[r - 1] + cp[r - 1];
      dc[r] = dc[r - 1] + cc[r - 1];
    }
  }
  const int tp = dp[np - 1] + cp[np - 1], tc = dc[np - 1] + cc[np - 1];
  own_particles.swap(keep_p);
  if (tp + tc == 0) return;
  std::vector<double> all_p(tp), all_c(tc);
  MPI_Allgatherv(send_p.data(), mine[0], MPI_DOUBLE, all_p.data(), cp.data(), dp.data(), MPI_DOUBLE, world);
  MPI_Allgatherv(send_c.data(), mine[1], MPI_DOUBLE, all_c.data(), cc.data(), dc.data(), MPI_DOUBLE, world);
  for (int k = 0; k < tp; k += PARTICLE_DOUBLES) {
    ParticleStep p = unpackParticle(&all_p[k]);
    const int m = atom->map(static_cast<int>(p.tag));
    p.reports = m >= 0 && m < nlocal;  // counted by its owner alone
    own_particles.push_back(p);
  }
  std::vector<ContactStep> gathered;
  for (int k = 0; k < tc; k += CONTACT_DOUBLES) gathered.push_back(unpackContact(&all_c[k]));
  std::stable_sort(gathered.begin(), gathered.end(), keyLess);
  for (size_t k = 0; k < gathered.size(); ++k)  // a pair across ranks arrives from both
    if (k == 0 || !sameKey(gathered[k], gathered[k - 1])) contacts.push_back(gathered[k]);
}
