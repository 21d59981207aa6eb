#include "hotbed/sim/gas_coupling.h"

#include "hotbed/core/timer.h"
#include "hotbed/coupling/voidage_deposition.h"

namespace hotbed::sim {

GasCoupling::GasCoupling(const params::CaseParams& p)
    : solver_(p),
      drag_(solver_.grid(), solver_.properties().density, solver_.properties().viscosity,
            p.gas.drag, p.gas.voidage_floor),
      cfd_dt_(p.numerics.cfd_time_step),
      dem_dt_(p.numerics.dem_time_step) {}

void GasCoupling::allocate(SimulationState& s) const {
  s.gas = solver_.initial_field();
  deposit(s);
  s.gas.voidage_old = s.gas.voidage;
}

void GasCoupling::deposit(SimulationState& s) const {
  coupling::deposit_voidage(s.gas.grid, s.particles, s.gas.voidage);
}

Status GasCoupling::gas_step(SimulationState& s, bool first) {
  WallTimer timer;
  s.gas.voidage_old = s.gas.voidage;
  deposit(s);
  if (first) {
    // The bed as it is: no ∂ε/∂t from the settling phase, drag of the gas at rest.
    s.gas.voidage_old = s.gas.voidage;
    drag_.freeze(s.gas, s.particles);
  }
  const gas::MomentumExchange exchange = drag_.exchange(s.particles, first ? 0.0 : cfd_dt_);
  coupling_seconds_ += timer.seconds();
  timer.reset();
  const Status solved = solver_.step(s.gas, exchange, cfd_dt_);
  gas_seconds_ += timer.seconds();
  timer.reset();
  if (Status st = solved; !st.ok()) {
    return Error{"gas step at t = " + std::to_string(s.time) + " s: " + st.error().message,
                 st.error().fields};
  }
  drag_.freeze(s.gas, s.particles);
  coupling_seconds_ += timer.seconds();
  return {};
}

void GasCoupling::add_forces(particles::ParticleStore& p) {
  WallTimer timer;
  drag_.add_drag(p, dem_dt_);
  coupling_seconds_ += timer.seconds();
}

}  // namespace hotbed::sim
