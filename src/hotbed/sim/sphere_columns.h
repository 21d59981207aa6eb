#pragma once
// The particle store's columns as the vector kernels take them (sim/isa/*.cpp): plain
// pointers to each component of each vector field and to the scalar fields, so a kernel
// compiled for another instruction set needs no engine type (isa.h).

#include <cstdint>

#include "hotbed/particles/particle_store.h"

namespace hotbed::sim {

struct SphereColumns {
  double *x, *y, *z;         ///< position [m]
  double *vx, *vy, *vz;      ///< velocity [m/s]
  double *wx, *wy, *wz;      ///< angular velocity [rad/s]
  double *fx, *fy, *fz;      ///< force [N]
  double *tx, *ty, *tz;      ///< torque [N m]
  const double* radius;      ///< [m]
  const double* mass;        ///< [kg]
  const double* inertia;     ///< [kg m²]
  const std::int32_t* body;  ///< −1: free sphere

  static SphereColumns of(particles::ParticleStore& p) {
    return {p.position.x.data(),
            p.position.y.data(),
            p.position.z.data(),
            p.velocity.x.data(),
            p.velocity.y.data(),
            p.velocity.z.data(),
            p.angular_velocity.x.data(),
            p.angular_velocity.y.data(),
            p.angular_velocity.z.data(),
            p.force.x.data(),
            p.force.y.data(),
            p.force.z.data(),
            p.torque.x.data(),
            p.torque.y.data(),
            p.torque.z.data(),
            p.radius.data(),
            p.mass.data(),
            p.inertia.data(),
            p.body.data()};
  }
};

}  // namespace hotbed::sim
