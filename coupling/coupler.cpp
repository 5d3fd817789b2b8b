#include "coupler.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include "core/momentum_exchange.h"
#include "core/rank_exchange.h"
#include "core/particle_state.h"

namespace Filtration {

namespace {

struct StuckSphere
{
  double x[3];
  double r;
  long tag;
};

struct LoadPart
{
  long tag;
  double F[3];
};

}  // namespace

Coupler::Coupler(ParticleSet &dem, FluidField &fluid, const CouplingSettings &settings, MPI_Comm comm)
  : dem_(dem), fluid_(fluid), settings_(settings), comm_(comm)
{
  if (!(settings.mu > 0.0)) throw std::invalid_argument("coupling: mu must be > 0");
  if (settings.demStepsPerInterval < 1) throw std::invalid_argument("coupling: demStepsPerInterval must be >= 1");
  apNormals_ = auxiliaryPointNormals(settings.apPoints);
  apAntipodes_ = auxiliaryPointAntipodes(apNormals_);
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &nprocs_);
#ifdef __GLIBC__
  // every interval builds and frees per-particle buffers of MBs (samples, queries, sources); by
  // default glibc maps such blocks afresh and trims the heap after them, so each interval paid the
  // page faults of zeroing them again (14 % of a 1e5-particle run). Freed memory stays in the heap.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
  Vec3 lo, hi;
  fluid_.localBounds(lo, hi);
  boundsLo_.resize(nprocs_);
  boundsHi_.resize(nprocs_);
  MPI_Allgather(lo.data(), 3, MPI_DOUBLE, boundsLo_.data(), 3, MPI_DOUBLE, comm_);
  MPI_Allgather(hi.data(), 3, MPI_DOUBLE, boundsHi_.data(), 3, MPI_DOUBLE, comm_);
}

void Coupler::exchange()
{
  const int n = dem_.nLocal();
  // The interval's forces act at the positions after steps 1..N: the fluid is sampled where the
  // particle will be at their middle, (N + 1)/2 steps on at its velocity (midpoint rule, second
  // order in the interval; for N = 1 where the step's force acts). Where that point is not in the
  // fluid (a particle on a wall), at the particle's position.
  const double lead = 0.5 * settings_.demStepsPerInterval * dem_.timestep();
  const PressureForce model = settings_.pressureForce;
  const int askedAtCentre = (model == PressureForce::paper                   ? withPressure
                                 : model == PressureForce::undisturbedStress ? withStress
                                                                             : velocityOnly) |
      (settings_.deposit && settings_.depositLoad == DepositLoad::darcy ? withDarcy : 0);
  withAuxiliaryPoints_ = sampledRemotely_ = 0;

  // 0. Most particles were sampled on this rank last time, are found by the walk from that cell,
  // are smaller than the auxiliary-point threshold and are no deposit: each is sampled and handed
  // to LIGGGHTS in one visit, no records built (the same samples as the general path below).
  // In chunks that stay in the L1 cache, sampled by one call of the fluid (walkAndSample).
  std::vector<int> rest;  // the others: particle indices
  const bool withStress = model == PressureForce::undisturbedStress;
  constexpr int chunk = 256;
  FluidField::WalkSample batch[chunk];
  int index[chunk];
  for (int first = 0; first < n; first += chunk) {
    int m = 0;
    for (int i = first; i < std::min(n, first + chunk); ++i) {
      int owner;
      long hint;
      dem_.sampleOwner(i, owner, hint);
      if (owner != rank_ || hint < 0 || (settings_.deposit && dem_.state(i) == IMMOBILISED)) {
        rest.push_back(i);
        continue;
      }
      index[m] = i;
      batch[m].x = dem_.position(i, lead);
      batch[m++].cell = hint;
    }
    fluid_.walkAndSample(batch, m, withStress);
    for (int j = 0; j < m; ++j) {
      const int i = index[j];
      const FluidField::WalkSample &s = batch[j];
      const double r = dem_.radius(i);
      if (s.cell < 0 || 2.0 * r > settings_.apThreshold * s.size) {
        rest.push_back(i);
        continue;
      }
      dem_.setSampleOwner(i, rank_, s.cell);
      dem_.setFluidVelocity(i, s.u);
      dem_.setFluidForce(i, withStress ? undisturbedStressForceAtCentre(r, s.f) : Vec3{0, 0, 0});
    }
  }
  std::sort(rest.begin(), rest.end());  // in index order, as one pass would have left them

  // 1. the rest's centres, from the cell the particle was sampled in last time when this rank owns it
  const int m = static_cast<int>(rest.size());
  std::vector<PointQuery> centres(m);
  std::vector<Vec3> x(m);
  std::vector<char> fresh(m);  // never sampled: inserted since the last exchange
  for (int j = 0; j < m; ++j) {
    const int i = rest[j];
    x[j] = dem_.position(i, lead);
    int owner;
    long cell;
    dem_.sampleOwner(i, owner, cell);
    fresh[j] = owner < 0;
    centres[j] = {j, cell, owner, {x[j][0], x[j][1], x[j][2]}};
  }
  std::vector<PointSample> centre = resolve(centres, askedAtCentre);
  std::vector<PointQuery> retry;
  for (int j = 0; j < m; ++j)
    if (centre[j].rank < 0) {
      x[j] = dem_.position(rest[j]);
      retry.push_back({j, centres[j].hint, centres[j].owner, {x[j][0], x[j][1], x[j][2]}});
    }
  const std::vector<PointSample> here = resolve(retry, askedAtCentre);  // collective, also when empty
  for (size_t k = 0; k < retry.size(); ++k) centre[retry[k].slot] = here[k];

  // 2. auxiliary points of the particles larger than apThreshold cells (where their centre is)
  std::vector<PointQuery> points;
  std::vector<int> firstPoint(m, -1);
  std::vector<char> deposited(m, 0);  // a deposit: its resistance (and load) are the Darcy term's
  const int M = static_cast<int>(apNormals_.size());
  for (int j = 0; j < m; ++j) {
    const int i = rest[j];
    deposited[j] = settings_.deposit && dem_.state(i) == IMMOBILISED;
    if (centre[j].rank < 0 || deposited[j] || 2.0 * dem_.radius(i) <= settings_.apThreshold * centre[j].cellSize)
      continue;
    firstPoint[j] = 0;
  }
  // M points for each particle with auxiliary points (millions at 1e5 such particles: no regrowth)
  points.reserve(static_cast<size_t>(M) *
                 std::count_if(firstPoint.begin(), firstPoint.end(), [](int k) { return k == 0; }));
  for (int j = 0; j < m; ++j) {
    if (firstPoint[j] < 0) continue;
    const double r = dem_.radius(rest[j]);
    firstPoint[j] = static_cast<int>(points.size());
    for (int a = 0; a < M; ++a) {
      const Vec3 &nm = apNormals_[a];
      // as it lies: beyond a periodic side, the walk from the centre's cell carries it across to
      // its image (resolve, auxiliary)
      points.push_back({static_cast<int>(points.size()),
                        centre[j].cell,
                        centre[j].rank,
                        {x[j][0] + r * nm[0], x[j][1] + r * nm[1], x[j][2] + r * nm[2]}});
    }
  }
  // collective: ranks without large particles take part with an empty list
  int anyPoints = !points.empty(), everywhere = 0;
  MPI_Allreduce(&anyPoints, &everywhere, 1, MPI_INT, MPI_MAX, comm_);
  const std::vector<PointSample> ap = everywhere ? resolve(points, askedAtCentre, true) : std::vector<PointSample>();

  // 3. hand the samples to LIGGGHTS; particles found on no rank are outside the fluid
  std::vector<long> outside;
  const bool darcyLoad = settings_.deposit && settings_.depositLoad == DepositLoad::darcy;
  const std::map<long, Vec3> integratedLoads = darcyLoad ? depositLoads() : std::map<long, Vec3>();
  const Vec3 G = fluid_.meanPressureGradient();
  std::vector<double> p(M);
  std::vector<char> inFluid(M);
  std::vector<Vec3> f;
  for (int j = 0; j < m; ++j) {
    const int i = rest[j];
    if (centre[j].rank < 0) {
      outside.push_back(dem_.tag(i));
      continue;
    }
    const double r = dem_.radius(i);
    Vec3 u = centre[j].u, Fp = {0, 0, 0};
    f.clear();
    if (firstPoint[j] >= 0) {
      Vec3 mean = {0, 0, 0};
      for (int a = 0; a < M; ++a) {
        const PointSample &s = ap[firstPoint[j] + a];
        inFluid[a] = s.rank >= 0;
        p[a] = s.p;
        if (inFluid[a]) f.push_back(s.f);
        for (int k = 0; k < 3; ++k) mean[k] += s.u[k] / M;
      }
      // the surface average is the drag's (Faxen) only with the whole surface in the fluid;
      // a particle touching a wall keeps its centre sample
      if (std::all_of(inFluid.begin(), inFluid.end(), [](char c) { return c != 0; })) {
        u = mean;
        ++withAuxiliaryPoints_;
      }
      if (model == PressureForce::paper)
        Fp = paperPressureForce(r, apNormals_, apAntipodes_, p, inFluid, centre[j].p, G);
    }
    if (model == PressureForce::undisturbedStress && !deposited[j])
      Fp = f.empty() ? undisturbedStressForceAtCentre(r, centre[j].f) : undisturbedStressForce(r, f);
    if (deposited[j] && settings_.depositLoad != DepositLoad::stokes) {
      // held at rest: a fluid velocity equal to its own gives it no drag; the load is Fp
      // darcy: integrated over the deposit's overlaps where the deposit field holds it, else
      // sampled at its centre (a deposit of this interval; depot mode)
      const auto integrated = integratedLoads.find(dem_.tag(i));
      const bool darcy = darcyLoad && (integrated != integratedLoads.end() || centre[j].phi > 0.0);
      if (darcy || settings_.depositLoad == DepositLoad::none) {
        Fp = !darcy ? Vec3{0, 0, 0}
            : integrated != integratedLoads.end()
            ? integrated->second
            : darcyDepositLoad(r, fluid_.density(), centre[j].R, centre[j].phi, u);
        u = dem_.velocity(i);
      }
    }
    dem_.setSampleOwner(i, centre[j].rank, centre[j].cell);
    dem_.setFluidVelocity(i, u);
    dem_.setFluidForce(i, Fp);
    if (fresh[j] && settings_.releaseAtFluidVelocity) dem_.setVelocity(i, u);
    sampledRemotely_ += centre[j].rank != rank_;
  }
  removedOutside_ += dem_.remove(outside);
}

std::map<long, Vec3> Coupler::depositLoads() const
{
  // h = rho R u / phi per cell, smoothed by the deposit kernel K (the adapter's): sum_i V_ic (K h)_c
  // over all deposits equals sum_c phi_c V_c h_c = the Darcy force, because K is self-adjoint
  std::vector<std::vector<LoadPart>> parts(nprocs_);
  if (fluid_.providesDepositLoad())
    for (const auto &entry : overlapCache_) {
      LoadPart part{entry.second.tag, {0, 0, 0}};
      for (const auto &cf : entry.second.cells) {
        const Vec3 h = fluid_.depositLoadDensity(cf.first);
        for (int k = 0; k < 3; ++k) part.F[k] += cf.second * fluid_.cellVolume(cf.first) * h[k];
      }
      parts[entry.second.owner].push_back(part);
    }
  std::map<long, Vec3> load;
  for (const LoadPart &p : exchangeWithRanks(comm_, parts)) {  // a deposit's images and its parts on other ranks
    Vec3 &F = load[p.tag];
    for (int k = 0; k < 3; ++k) F[k] += p.F[k];
  }
  return load;
}

void Coupler::advance()
{
  if (settings_.rampEvery > 0) {
    if (intervals_ > 0 && intervals_ % settings_.rampEvery == 0) flowScale_ *= settings_.rampGrowth;
    if (intervals_ % settings_.rampEvery == 0) { dem_.setFlowScale(flowScale_); }
  }
  ++intervals_;
  // LIGGGHTS refuses to set up a run without particles ("atom types must start from 1") unless
  // an injection gives it their type
  long n = dem_.nLocal(), total = 0;
  MPI_Allreduce(&n, &total, 1, MPI_LONG, MPI_SUM, comm_);
  // with a law without Re the DEM may sum the sources in its last half kick (feedback)
  fold_.done = false;
  if (settings_.foldSources && !dragDependsOnRe(settings_.law)) {
    fold_.rank = rank_;
    fold_.betaPerD = 3.0 * M_PI * settings_.mu * dragCorrection(settings_.law, 0.0);
    fold_.perInterval = 1.0 / (settings_.demStepsPerInterval * dem_.timestep());
    const size_t size = 4 * static_cast<size_t>(fluid_.nCells());
    if (fold_.cells.size() != size) fold_.cells.assign(size, 0.0);  // else zeroed as feedback took them
    dem_.foldSources(&fold_);
  }
  if (total > 0 || dem_.pendingInsertions() > 0) dem_.run(settings_.demStepsPerInterval);
  dem_.foldSources(nullptr);  // a fold is asked for one run
}

void Coupler::feedback()
{
  const double perInterval = 1.0 / (settings_.demStepsPerInterval * dem_.timestep());
  const double rho = fluid_.density();
  const bool reynoldsDependent = dragDependsOnRe(settings_.law);
  lastFluidForce_ = {0, 0, 0};
  depositChanged_ = false;
  // a particle sampled on this rank adds its source here at once; the others' records are sent
  // to the rank owning the cell (the same on every rank: the fluid's source is cleared by all)
  std::vector<std::vector<ParticleDrag>> items(nprocs_);
  std::vector<std::vector<StuckSphere>> spheres(nprocs_);
  if (settings_.momentumFeedback) fluid_.clearMomentumSource();
  // the sources of the particles sampled here, handed to the fluid 256 at a time (in order)
  constexpr int chunk = 256;
  ParticleDrag own[chunk];
  int owned = 0;
  auto take = [&](int i) {
    // the sample travels with the particle: LIGGGHTS may have moved it to another rank since
    int owner;
    long cell;
    dem_.sampleOwner(i, owner, cell);
    const Vec3 J = dem_.takeFluidImpulse(i);
    if (owner < 0) return;  // inserted during the interval: next time
    const Vec3 u = dem_.fluidVelocity(i), v = dem_.velocity(i);
    const double d = 2.0 * dem_.radius(i);
    double Re = 0.0;  // phi(Re) only where the law needs Re
    if (reynoldsDependent) {
      const double w2 = (u[0] - v[0]) * (u[0] - v[0]) + (u[1] - v[1]) * (u[1] - v[1]) + (u[2] - v[2]) * (u[2] - v[2]);
      Re = rho * std::sqrt(w2) * d / settings_.mu;
    }
    const double correction = dragCorrection(settings_.law, Re);
    const ParticleDrag item{cell,
                            3.0 * M_PI * settings_.mu * d * correction,
                            u,
                            {J[0] * perInterval, J[1] * perInterval, J[2] * perInterval}};
    // with a deposit field, the resistance of immobilised particles is the Darcy term's
    const bool inDeposit = settings_.deposit && dem_.state(i) == IMMOBILISED;
    if (!inDeposit) {
      for (int k = 0; k < 3; ++k) lastFluidForce_[k] -= item.meanDrag[k];
      if (settings_.momentumFeedback) {
        if (owner == rank_) {
          own[owned++] = item;
          if (owned == chunk) {
            fluid_.addParticleSources(own, owned, rho);
            owned = 0;
          }
        } else
          items[owner].push_back(item);
      }
    }
    if (inDeposit) {
      // a deposit across a periodic side fills the cells on the other side too
      const double r = dem_.radius(i);
      const Vec3 x = dem_.position(i);
      for (const Vec3 &y : dem_.periodicImages(x, r))
        for (int rk : ranksHolding({y[0] - r, y[1] - r, y[2] - r}, {y[0] + r, y[1] + r, y[2] + r}))
          spheres[rk].push_back({{y[0], y[1], y[2]}, r, dem_.tag(i)});
    }
  };
  sourcesFolded_ = fold_.done;
  if (fold_.done) {
    // the DEM summed the sources of the particles sampled here (core/folded_sources.h): the
    // cells' sums, zeroed for the next interval, and a pass over the particles it left
    double *cells = fold_.cells.data();
    for (long c = 0; c < static_cast<long>(fold_.cells.size() / 4); ++c) {
      double *a = cells + 4 * c;
      if (a[0] == 0.0 && a[1] == 0.0 && a[2] == 0.0 && a[3] == 0.0) continue;
      const double rhoV = rho * fluid_.cellVolume(c);
      if (settings_.momentumFeedback) fluid_.addMomentumSource(c, a[0] / rhoV, {a[1] / rhoV, a[2] / rhoV, a[3] / rhoV});
      a[0] = a[1] = a[2] = a[3] = 0.0;
    }
    for (int k = 0; k < 3; ++k) lastFluidForce_[k] -= fold_.drag[k];
    for (int i : fold_.rest) take(i);
    fold_.done = false;
  } else {
    for (int i = 0; i < dem_.nLocal(); ++i) take(i);
  }
  if (owned > 0) fluid_.addParticleSources(own, owned, rho);
  if (settings_.momentumFeedback) {  // the same on every rank
    if (nprocs_ > 1) addParticleMomentumSource(fluid_, exchangeWithRanks(comm_, items));
    fluid_.finishMomentumSource();
  }
  std::vector<int> sentBy;
  const std::vector<StuckSphere> stuck = exchangeWithRanks(comm_, spheres, &sentBy);
  if (!settings_.deposit) return;
  // rebuilt only when the deposits changed: order-independent sums over them, on every rank
  double mark[6] = {0, 0, 0, 0, 0, 0}, all[6];
  for (const StuckSphere &s : stuck) {
    mark[0] += 1;
    for (int k = 0; k < 3; ++k) mark[1 + k] += s.x[k];
    mark[4] += s.r;
    mark[5] += s.x[0] * s.x[0] + s.x[1] * s.x[1] + s.x[2] * s.x[2];
  }
  MPI_Allreduce(mark, all, 6, MPI_DOUBLE, MPI_SUM, comm_);
  if (std::equal(all, all + 6, depositMark_)) return;
  std::copy(all, all + 6, depositMark_);
  depositChanged_ = true;
  const double t0 = MPI_Wtime();
  std::vector<Sphere> local;
  for (const StuckSphere &s : stuck) local.push_back({{s.x[0], s.x[1], s.x[2]}, s.r});
  const bool drag = settings_.depositMode == DepositMode::continuous && fluid_.wantsDepositDrag();
  std::vector<CellFractions> overlaps;
  if (settings_.depositMode == DepositMode::continuous) {
    std::map<std::array<double, 4>, CachedDeposit> present;
    for (size_t j = 0; j < local.size(); ++j) {
      const Sphere &s = local[j];
      const std::array<double, 4> key = {s.centre[0], s.centre[1], s.centre[2], s.radius};
      auto known = overlapCache_.find(key);
      CachedDeposit &entry = present[key];
      entry.cells = known != overlapCache_.end() ? known->second.cells : sphereOverlaps(fluid_, {s})[0];
      entry.tag = stuck[j].tag;
      entry.owner = sentBy[j];
      overlaps.push_back(entry.cells);
    }
    overlapCache_.swap(present);
  }
  fluid_.clearDeposit();
  const std::map<long, double> solid = depositCells(fluid_, local, settings_.depositMode, overlaps);
  for (const auto &c : solid) fluid_.setDeposit(c.first, c.second);
  fluid_.finishDeposit();
  if (drag) {
    fluid_.clearDepositDrag();
    for (const auto &c : depositDragCells(fluid_, local, overlaps, solid, settings_.mu / fluid_.density()))
      fluid_.setDepositDrag(c.first, c.second);
    fluid_.finishDepositDrag();
  }
  depositSeconds_ += MPI_Wtime() - t0;
}

}  // namespace Filtration
