#include "hotbed/sim/gas_coupling.h"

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
  s.drag_sum = drag_.accumulator();
}

void GasCoupling::deposit(SimulationState& s) const {
  coupling::deposit_voidage(s.gas.grid, s.particles, s.gas.voidage);
}

Status GasCoupling::gas_step(SimulationState& s) {
  const bool have_average = drag_.accumulator().weight > 0.0;
  s.gas.voidage_old = s.gas.voidage;
  deposit(s);
  // The first gas step starts from the bed as it is: no ∂ε/∂t from the settling phase.
  if (!have_average) s.gas.voidage_old = s.gas.voidage;
  const gas::MomentumExchange exchange =
      have_average ? drag_.take_exchange() : drag_.exchange_now(s.gas, s.particles);
  if (Status st = solver_.step(s.gas, exchange, cfd_dt_); !st.ok()) {
    return Error{"gas step at t = " + std::to_string(s.time) + " s: " + st.error().message,
                 st.error().fields};
  }
  frozen_ = &s.gas;
  return {};
}

Status GasCoupling::restore(const SimulationState& s) {
  frozen_ = &s.gas;
  return drag_.set_accumulator(s.drag_sum);
}

void GasCoupling::add_forces(particles::ParticleStore& p) {
  if (frozen_) drag_.add_drag(*frozen_, p, dem_dt_);
}

}  // namespace hotbed::sim
