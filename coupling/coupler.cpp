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
}

void Coupler::exchange()
{
  std::vector<long> outside;
  std::map<long, long> cells;
  for (int i = 0; i < dem_.nLocal(); ++i) {
    const long tag = dem_.tag(i);
    const auto hint = cellOfTag_.find(tag);
    const long cell = fluid_.locate(dem_.position(i), hint == cellOfTag_.end() ? -1 : hint->second);
    if (cell < 0) {
      outside.push_back(tag);
      continue;
    }
    cells[tag] = cell;
    dem_.setFluidVelocity(i, fluid_.velocity(cell, dem_.position(i)));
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
