#include "coupler.h"

#include <cmath>
#include <stdexcept>
#include "core/momentum_exchange.h"
#include "core/rank_exchange.h"
#include "particle_state.h"

namespace Filtration {

namespace {

struct Request
{
  long tag;
  double x[3];
  double r;
};

struct SourceItem
{
  long cell;
  double beta;
  double u[3];
  double D[3];
};

struct StuckSphere
{
  double x[3];
  double r;
};

}  // namespace

Coupler::Coupler(DemHost &dem, FluidField &fluid, const CouplingSettings &settings, MPI_Comm comm)
  : dem_(dem), fluid_(fluid), settings_(settings), comm_(comm)
{
  if (!(settings.mu > 0.0)) throw std::invalid_argument("coupling: mu must be > 0");
  if (settings.demStepsPerInterval < 1) throw std::invalid_argument("coupling: demStepsPerInterval must be >= 1");
  apNormals_ = auxiliaryPointNormals(settings.apPoints);
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &nprocs_);
  Vec3 lo, hi;
  fluid_.localBounds(lo, hi);
  boundsLo_.resize(nprocs_);
  boundsHi_.resize(nprocs_);
  MPI_Allgather(lo.data(), 3, MPI_DOUBLE, boundsLo_.data(), 3, MPI_DOUBLE, comm_);
  MPI_Allgather(hi.data(), 3, MPI_DOUBLE, boundsHi_.data(), 3, MPI_DOUBLE, comm_);
}

std::vector<int> Coupler::ranksHolding(const Vec3 &lo, const Vec3 &hi) const
{
  std::vector<int> ranks;
  for (int r = 0; r < nprocs_; ++r) {
    bool overlap = true;
    for (int k = 0; k < 3; ++k) overlap = overlap && lo[k] <= boundsHi_[r][k] && hi[k] >= boundsLo_[r][k];
    if (overlap) ranks.push_back(r);
  }
  return ranks;
}

Coupler::Sample Coupler::sampleHere(long tag, const Vec3 &x, double r, long cell) const
{
  Sample s{tag, 1, cell, {0, 0, 0}, {0, 0, 0}, 0};
  const Vec3 u = fluid_.velocity(cell, x);
  for (int k = 0; k < 3; ++k) s.u[k] = u[k];
  if (2.0 * r <= settings_.apThreshold * fluid_.cellSize(cell)) return s;
  // auxiliary points: all must lie on this rank's part, else the centre sample stands
  std::vector<double> p;
  Vec3 sum = {0, 0, 0};
  long hint = cell;
  for (const Vec3 &n : apNormals_) {
    const Vec3 y = {x[0] + r * n[0], x[1] + r * n[1], x[2] + r * n[2]};
    hint = fluid_.locate(y, hint);
    if (hint < 0) return s;
    const Vec3 uy = fluid_.velocity(hint, y);
    for (int k = 0; k < 3; ++k) sum[k] += uy[k] / apNormals_.size();
    p.push_back(fluid_.pressure(hint, y));
  }
  const Vec3 Fp = auxiliaryPointPressureForce(r, apNormals_, p);
  for (int k = 0; k < 3; ++k) {
    s.u[k] = sum[k];
    s.Fp[k] = Fp[k];
  }
  s.withPoints = 1;
  return s;
}

void Coupler::exchange()
{
  dem_.bindProperties();
  std::map<long, std::pair<int, Sample>> samples;
  std::map<long, long> hints;
  std::vector<std::vector<Request>> requests(nprocs_);
  std::map<long, int> indexOfTag;
  for (int i = 0; i < dem_.nLocal(); ++i) {
    const long tag = dem_.tag(i);
    indexOfTag[tag] = i;
    const Vec3 x = dem_.position(i);
    const auto h = hint_.find(tag);
    const long cell = fluid_.locate(x, h == hint_.end() ? -1 : h->second);
    if (cell >= 0) {
      samples[tag] = {rank_, sampleHere(tag, x, dem_.radius(i), cell)};
      hints[tag] = cell;
      continue;
    }
    for (int r : ranksHolding(x, x))
      if (r != rank_) requests[r].push_back({tag, {x[0], x[1], x[2]}, dem_.radius(i)});
  }
  // owners answer the particles they hold; the first owner found wins
  std::vector<int> from;
  const std::vector<Request> asked = exchangeWithRanks(comm_, requests, &from);
  std::vector<std::vector<Sample>> replies(nprocs_);
  for (size_t k = 0; k < asked.size(); ++k) {
    const Vec3 x = {asked[k].x[0], asked[k].x[1], asked[k].x[2]};
    const long cell = fluid_.locate(x, -1);
    if (cell >= 0) replies[from[k]].push_back(sampleHere(asked[k].tag, x, asked[k].r, cell));
  }
  std::vector<int> owner;
  const std::vector<Sample> answered = exchangeWithRanks(comm_, replies, &owner);
  for (size_t k = 0; k < answered.size(); ++k)
    if (!samples.count(answered[k].tag)) samples[answered[k].tag] = {owner[k], answered[k]};

  std::vector<long> outside;
  withAuxiliaryPoints_ = sampledRemotely_ = 0;
  for (const auto &entry : indexOfTag) {
    const auto s = samples.find(entry.first);
    if (s == samples.end()) {
      outside.push_back(entry.first);
      continue;
    }
    const Sample &smp = s->second.second;
    dem_.setSampleOwner(entry.second, s->second.first, smp.cell);
    dem_.setFluidVelocity(entry.second, {smp.u[0], smp.u[1], smp.u[2]});
    dem_.setFluidForce(entry.second, {smp.Fp[0], smp.Fp[1], smp.Fp[2]});
    withAuxiliaryPoints_ += smp.withPoints;
    sampledRemotely_ += s->second.first != rank_;
  }
  hint_.swap(hints);
  removedOutside_ += dem_.remove(outside);
}

void Coupler::advance()
{
  dem_.run(settings_.demStepsPerInterval);
}

void Coupler::feedback()
{
  dem_.bindProperties();
  const double interval = settings_.demStepsPerInterval * dem_.timestep();
  lastFluidForce_ = {0, 0, 0};
  std::vector<std::vector<SourceItem>> items(nprocs_);
  std::vector<std::vector<StuckSphere>> spheres(nprocs_);
  for (int i = 0; i < dem_.nLocal(); ++i) {
    // the sample travels with the particle: LIGGGHTS may have moved it to another rank since
    int owner;
    long cell;
    dem_.sampleOwner(i, owner, cell);
    const Vec3 J = dem_.takeDragImpulse(i);
    if (owner < 0) continue;                          // inserted during the interval: next time
    const Vec3 u = dem_.fluidVelocity(i), v = dem_.velocity(i), x = dem_.position(i);
    const double d = 2.0 * dem_.radius(i);
    const double Re = fluid_.density() * std::hypot(u[0] - v[0], u[1] - v[1], u[2] - v[2]) * d / settings_.mu;
    SourceItem item{cell, 3.0 * M_PI * settings_.mu * d * dragCorrection(settings_.law, Re),
                    {u[0], u[1], u[2]}, {J[0] / interval, J[1] / interval, J[2] / interval}};
    for (int k = 0; k < 3; ++k) lastFluidForce_[k] -= item.D[k];
    items[owner].push_back(item);
    if (settings_.deposit && dem_.state(i) == IMMOBILISED) {
      const double r = dem_.radius(i);
      for (int rk : ranksHolding({x[0] - r, x[1] - r, x[2] - r}, {x[0] + r, x[1] + r, x[2] + r}))
        spheres[rk].push_back({{x[0], x[1], x[2]}, r});
    }
  }
  const std::vector<SourceItem> mine = exchangeWithRanks(comm_, items);
  if (settings_.momentumFeedback) {
    fluid_.clearMomentumSource();
    std::vector<ParticleDrag> drag;
    for (const SourceItem &it : mine)
      drag.push_back({it.cell, it.beta, {it.u[0], it.u[1], it.u[2]}, {it.D[0], it.D[1], it.D[2]}});
    addParticleMomentumSource(fluid_, drag);
  }
  const std::vector<StuckSphere> stuck = exchangeWithRanks(comm_, spheres);
  if (settings_.deposit) {
    std::vector<Sphere> local;
    for (const StuckSphere &s : stuck) local.push_back({{s.x[0], s.x[1], s.x[2]}, s.r});
    for (const auto &c : depositCells(fluid_, local, settings_.depositMode)) fluid_.setDeposit(c.first, c.second);
  }
}

}  // namespace Filtration
