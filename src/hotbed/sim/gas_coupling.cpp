#include "hotbed/sim/gas_coupling.h"

#include "hotbed/core/timer.h"
#include "hotbed/coupling/monolayer_voidage.h"
#include "hotbed/coupling/voidage_deposition.h"
#include "hotbed/gas/inlet_jet.h"
#include "hotbed/gas/inlet_ramp.h"

namespace hotbed::sim {

GasCoupling::GasCoupling(const params::CaseParams& p)
    : solver_(p),
      drag_(solver_.grid(), solver_.properties().density, solver_.properties().viscosity,
            p.gas.drag, p.gas.voidage_floor),
      cfd_dt_(p.numerics.cfd_time_step),
      dem_dt_(p.numerics.dem_time_step),
      full_inlet_velocity_(p.gas.inlet_superficial_velocity),
      inlet_ramp_(p.gas.inlet_velocity_ramp),
      jet_(p.gas.jet),
      jet_faces_(gas::jet_faces(solver_.grid(), p.gas.jet)),
      voidage_model_(p.gas.voidage_model) {
  // A ramped inlet starts from gas at rest.
  solver_.set_inlet_velocity(gas::ramped_inlet_velocity(full_inlet_velocity_, inlet_ramp_, 0.0));
  if (!p.energy.enabled) return;
  energy_.emplace(p);
  std::vector<double> heat_capacity;
  for (const params::MaterialParams& m : p.materials) heat_capacity.push_back(m.heat_capacity);
  const gas::GasProperties& g = solver_.properties();
  heat_.emplace(solver_.grid(), g.density, g.viscosity, g.conductivity, g.heat_capacity,
                p.energy.nusselt, p.gas.voidage_floor, std::move(heat_capacity));
}

void GasCoupling::set_jet(double inlet, double since_gas_on) {
  if (!jet_.enabled) return;
  std::vector<double> profile;  // empty while the jet is shut: the uniform inlet
  if (gas::jet_open(jet_, since_gas_on))
    profile = gas::inlet_profile(solver_.grid(), inlet, jet_faces_, jet_.velocity);
  if (energy_) energy_->set_inlet_profile(profile);
  solver_.set_inlet_profile(std::move(profile));
}

double GasCoupling::particle_enthalpy(const SimulationState& s) const {
  double h = 0.0;
  const auto& p = s.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    h += p.mass[i] * heat_->particle_heat_capacity()[p.material[i]] * p.temperature[i];
  // Those that left through the top took their enthalpy with them; it still counts, so that
  // the balance of the spheres' enthalpy closes against the heat the gas gave them.
  for (const particles::ElutriatedSphere& e : s.elutriated)
    h += e.mass * heat_->particle_heat_capacity()[e.material] * e.temperature;
  return h;
}

void GasCoupling::allocate(SimulationState& s) const {
  s.gas = solver_.initial_field();
  deposit(s);
  s.gas.voidage_old = s.gas.voidage;
}

void GasCoupling::deposit(SimulationState& s) const {
  if (voidage_model_ == params::VoidageModel::kMonolayer3D)
    coupling::deposit_monolayer_voidage(s.gas.grid, s.particles, s.gas.voidage);
  else
    coupling::deposit_voidage(s.gas.grid, s.particles, s.gas.voidage);
}

Status GasCoupling::gas_step(SimulationState& s, bool first, double since_gas_on) {
  WallTimer timer;
  const double inlet =
      gas::ramped_inlet_velocity(full_inlet_velocity_, inlet_ramp_, since_gas_on + cfd_dt_);
  solver_.set_inlet_velocity(inlet);
  if (energy_) energy_->set_inlet_velocity(inlet);
  set_jet(inlet, since_gas_on + cfd_dt_);
  s.gas.voidage_old = s.gas.voidage;
  deposit(s);
  if (first) {
    // The bed as it is: no ∂ε/∂t from the settling phase, drag of the gas at rest.
    s.gas.voidage_old = s.gas.voidage;
    drag_.freeze(s.gas, s.particles);
    if (energy_) {  // the energy accounting starts from the bed as the gas first sees it
      s.gas_enthalpy_start = energy_->gas_enthalpy(s.gas);
      s.particle_enthalpy_start = particle_enthalpy(s);
    }
  }
  const gas::MomentumExchange exchange = drag_.exchange(s.particles, first ? 0.0 : cfd_dt_);
  coupling_seconds_ += timer.seconds();
  timer.reset();
  // The heat the spheres took since the last freeze (none before the first).
  const std::vector<double> uptake =
      heat_ ? heat_->heat_uptake(s.particles, cfd_dt_) : std::vector<double>{};
  heat_seconds_ += timer.seconds();
  timer.reset();
  Status solved = solver_.step(s.gas, exchange, cfd_dt_);
  gas_seconds_ += timer.seconds();
  timer.reset();
  if (solved.ok() && energy_) solved = energy_->step(s.gas, uptake, cfd_dt_);
  heat_seconds_ += timer.seconds();
  timer.reset();
  if (Status st = solved; !st.ok()) {
    return Error{"gas step at t = " + std::to_string(s.time) + " s: " + st.error().message,
                 st.error().fields};
  }
  drag_.freeze(s.gas, s.particles);
  coupling_seconds_ += timer.seconds();
  timer.reset();
  if (heat_) heat_->freeze(s.gas, s.particles);  // after the drag's: it uses the frozen U
  heat_seconds_ += timer.seconds();
  return {};
}

void GasCoupling::add_forces(particles::ParticleStore& p) {
  WallTimer timer;
  drag_.add_drag(p, dem_dt_);
  coupling_seconds_ += timer.seconds();
  if (heat_) {
    timer.reset();
    heat_->add_heat(p, dem_dt_);
    heat_seconds_ += timer.seconds();
  }
}

}  // namespace hotbed::sim
