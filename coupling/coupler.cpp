#include "coupler.h"

#include <cmath>
#include <stdexcept>
#include "core/momentum_exchange.h"
#include "particle_state.h"

namespace Filtration {

Coupler::Coupler(DemHost &dem, FluidField &fluid, const CouplingSettings &settings)
  : dem_(dem), fluid_(fluid), settings_(settings)
{
  if (!(settings.mu > 0.0)) throw std::invalid_argument("coupling: mu must be > 0");
  if (settings.demStepsPerInterval < 1) throw std::invalid_argument("coupling: demStepsPerInterval must be >= 1");
  apNormals_ = auxiliaryPointNormals(settings.apPoints);
}

void Coupler::exchange()
{
  std::vector<long> outside;
  std::map<long, long> cells;
  withAuxiliaryPoints_ = 0;
  for (int i = 0; i < dem_.nLocal(); ++i) {
    const long tag = dem_.tag(i);
    const auto hint = cellOfTag_.find(tag);
    const long cell = fluid_.locate(dem_.position(i), hint == cellOfTag_.end() ? -1 : hint->second);
    if (cell < 0) {
      outside.push_back(tag);
      continue;
    }
    cells[tag] = cell;
    const Vec3 x = dem_.position(i);
    const double r = dem_.radius(i);
    Vec3 u = fluid_.velocity(cell, x), Fp = {0, 0, 0};
    if (2.0 * r > settings_.apThreshold * fluid_.cellSize(cell)) {
      // auxiliary points; a particle with points off this rank's mesh keeps the centre sample
      std::vector<double> p;
      Vec3 sum = {0, 0, 0};
      long hintAp = cell;
      for (const Vec3 &n : apNormals_) {
        const Vec3 y = {x[0] + r * n[0], x[1] + r * n[1], x[2] + r * n[2]};
        hintAp = fluid_.locate(y, hintAp);
        if (hintAp < 0) break;
        const Vec3 uy = fluid_.velocity(hintAp, y);
        for (int k = 0; k < 3; ++k) sum[k] += uy[k] / apNormals_.size();
        p.push_back(fluid_.pressure(hintAp, y));
      }
      if (p.size() == apNormals_.size()) {
        u = sum;
        Fp = auxiliaryPointPressureForce(r, apNormals_, p);
        ++withAuxiliaryPoints_;
      }
    }
    dem_.setFluidVelocity(i, u);
    dem_.setFluidForce(i, Fp);
  }
  cellOfTag_.swap(cells);
  removedOutside_ += dem_.remove(outside);
}

void Coupler::advance()
{
  dem_.run(settings_.demStepsPerInterval);
}

void Coupler::feedback()
{
  const double interval = settings_.demStepsPerInterval * dem_.timestep();
  lastFluidForce_ = {0, 0, 0};
  if (settings_.momentumFeedback) fluid_.clearMomentumSource();
  std::vector<Sphere> stuck;
  std::vector<ParticleDrag> drag;
  for (int i = 0; i < dem_.nLocal(); ++i) {
    const Vec3 J = dem_.takeDragImpulse(i);
    const Vec3 x = dem_.position(i);
    const long cell = fluid_.locate(x, -1);
    if (cell < 0) continue;                                   // left the mesh: removed next exchange
    if (dem_.state(i) == IMMOBILISED) stuck.push_back({x, dem_.radius(i)});
    const Vec3 u = fluid_.velocity(cell, x), v = dem_.velocity(i);
    const double d = 2.0 * dem_.radius(i);
    const double Re = fluid_.density() * std::hypot(u[0] - v[0], u[1] - v[1], u[2] - v[2]) * d / settings_.mu;
    drag.push_back({cell, 3.0 * M_PI * settings_.mu * d * dragCorrection(settings_.law, Re), u,
                    {J[0] / interval, J[1] / interval, J[2] / interval}});
    for (int k = 0; k < 3; ++k) lastFluidForce_[k] -= drag.back().meanDrag[k];
  }
  if (settings_.momentumFeedback) addParticleMomentumSource(fluid_, drag);
  if (settings_.deposit)
    for (const auto &c : depositCells(fluid_, stuck, settings_.depositMode)) fluid_.setDeposit(c.first, c.second);
}

}  // namespace Filtration
