#include "hotbed/particles/particle_store.h"

#include "hotbed/core/constants.h"

namespace hotbed::particles {

std::size_t ParticleStore::add(const Vec3& x, const Vec3& v, const Vec3& w, double r,
                               double density, double temperature_k, int material_index) {
  const double m = density * 4.0 / 3.0 * kPi * r * r * r;
  position.push_back(x);
  velocity.push_back(v);
  angular_velocity.push_back(w);
  force.push_back(Vec3::Zero());
  torque.push_back(Vec3::Zero());
  radius.push_back(r);
  mass.push_back(m);
  inertia.push_back(0.4 * m * r * r);
  temperature.push_back(temperature_k);
  material.push_back(material_index);
  body.push_back(-1);
  return radius.size() - 1;
}

void ParticleStore::resize(std::size_t n) {
  position.resize(n, Vec3::Zero());
  velocity.resize(n, Vec3::Zero());
  angular_velocity.resize(n, Vec3::Zero());
  force.resize(n, Vec3::Zero());
  torque.resize(n, Vec3::Zero());
  radius.resize(n, 0.0);
  mass.resize(n, 0.0);
  inertia.resize(n, 0.0);
  temperature.resize(n, 0.0);
  material.resize(n, 0);
  body.resize(n, -1);
}

}  // namespace hotbed::particles
