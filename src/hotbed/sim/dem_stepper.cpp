#include "hotbed/sim/dem_stepper.h"

#include <algorithm>
#include <cmath>

#include "hotbed/bodies/multisphere_merge.h"
#include "hotbed/bodies/rigid_integration.h"
#include "hotbed/contact/contact_law.h"
#include "hotbed/contact/contact_law_builder.h"
#include "hotbed/contact/contact_timing.h"
#include "hotbed/neighbor/spatial_order.h"
#include "hotbed/sim/elutriation.h"
#include "hotbed/sim/thread_share.h"

namespace hotbed::sim {

namespace {

// First particle of thread t's share when the half list is cut into equal numbers of entries.
int range_begin(const neighbor::VerletList& list, int t, int threads) {
  const int n = list.particles();
  if (t <= 0) return 0;
  if (t >= threads) return n;
  const std::int64_t target = list.entries() * t / threads;
  const auto& offsets = list.offsets();
  return static_cast<int>(std::lower_bound(offsets.begin(), offsets.begin() + n, target) -
                          offsets.begin());
}

}  // namespace

// A pair's force on i (j gets its negative) and the torques about each centre.
inline void DemStepper::ForceSink::add(int i, int j, const Vec3& f, const Vec3& torque_i,
                                       const Vec3& torque_j) const {
  fx[i] += f[0];
  fy[i] += f[1];
  fz[i] += f[2];
  fx[j] -= f[0];
  fy[j] -= f[1];
  fz[j] -= f[2];
  tx[i] += torque_i[0];
  ty[i] += torque_i[1];
  tz[i] += torque_i[2];
  tx[j] += torque_j[0];
  ty[j] += torque_j[1];
  tz[j] += torque_j[2];
}

DemStepper::ForceSink DemStepper::ForceSink::of(Vec3Column& force, Vec3Column& torque) {
  return {force.x.data(),  force.y.data(),  force.z.data(),
          torque.x.data(), torque.y.data(), torque.z.data()};
}

DemStepper::DemStepper(const params::CaseParams& p, int threads)
    : isa_(selected_isa()),
      coefficients_(contact::make_coefficients(p.contact, p.materials)),
      bridges_(p),
      walls_(contact::make_walls(p.geometry)),
      gravity_(p.gravity.enabled ? p.gravity.acceleration : Vec3::Zero()),
      dt_(p.numerics.dem_time_step),
      rotation_(p.agglomerates.frozen_rotation ? bodies::BodyRotation::kFrozen
                                               : bodies::BodyRotation::kFree),
      box_lo_(Vec3::Zero()),
      box_hi_(p.geometry.width, p.geometry.thickness, p.geometry.height),
      threads_(std::max(1, threads)),
      force_buffers_(threads_ - 1),
      torque_buffers_(threads_ - 1),
      batch_kernel_(pair_batch_kernel(isa_)),
      plate_kernel_(plate_wall_kernel(isa_)),
      sphere_kernels_(sphere_pass_kernels(isa_)) {
  // An unknown or incompatible law was refused by params::validate(); the default remains.
  (void)contact::choose_law(p.contact, law_);
  if (coefficients_.materials() == 1) uniform_ = &coefficients_.pair(0, 0);
}

int DemStepper::threads_for(std::size_t particles, int requested) {
  const int useful = static_cast<int>(particles / kMinParticlesPerThread);
  return std::clamp(useful, 1, std::max(1, requested));
}

void DemStepper::prepare(SimulationState& s) {
  team_ = threads_for(s.particles.size(), threads_);
  if (s.walls.spheres() != s.particles.size()) s.reset_wall_history();
  sort_spatially(s);
  s.neighbors.build(s.particles.position.to_vectors(), s.particles.radius);
  s.pairs.reset(static_cast<std::size_t>(s.neighbors.entries()));
  // The forces of the initial positions start the first half kick; evaluating them must not
  // advance the contact history (the tangential displacement and the contact time).
  const std::vector<Vec3> pair_shear = s.pairs.shear;
  const auto wall_shear = s.walls.shear;  // the touching flags keep the contacts found
  const std::vector<double> contact_time = s.pairs.contact_time;
  contact::with_law(law_, [&](auto law) { compute_forces<decltype(law)>(s); });
  s.pairs.shear = pair_shear;
  s.pairs.contact_time = contact_time;
  s.walls.shear = wall_shear;
}

Status DemStepper::step(SimulationState& s, ParticleForcing* forcing, bool bridging) {
  team_ = threads_for(s.particles.size(), threads_);
  const bool moved_far = integrate_first_half(s);
  if (moved_far) rebuild_neighbors(s);
  contact::with_law(law_, [&](auto law) {
    using Law = decltype(law);
    compute_pair_forces<Law>(s, true, bridging);
    finish_forces_and_integrate<Law>(s, true, forcing);
  });
  ++s.step;
  s.time = static_cast<double>(s.step) * dt_;
  return finish_bridges(s);
}

std::vector<double> DemStepper::bridge_cohesion(const SimulationState& s) const {
  std::vector<double> forces;
  const auto& list = s.neighbors;
  for (int i = 0; i < list.particles(); ++i) {
    const auto neighbors = list.neighbors_of(i);
    for (std::size_t m = 0; m < neighbors.size(); ++m) {
      const std::int64_t k = list.offset(i) + static_cast<std::int64_t>(m);
      if (s.pairs.touching[k] && s.pairs.neck_squared[k] > 0.0)
        forces.push_back(bridges_.cohesion(s.pairs, k, s.particles, i, neighbors[m]));
    }
  }
  return forces;
}

double DemStepper::time_after_onset(double overlap, const Vec3& normal, const Vec3& v_i,
                                    const Vec3& v_j) const {
  return dt_ * contact::onset_fraction(overlap, contact::overlap_rate(normal, v_i, v_j), dt_);
}

double DemStepper::time_before_opening(const particles::ParticleStore& p, int i, int j) const {
  const Vec3 d = p.position[j] - p.position[i];
  const double dist = d.norm();
  if (!(dist > 0.0)) return dt_;
  const Vec3 normal = d / dist;
  const double overlap = p.radius[i] + p.radius[j] - dist;
  return dt_ * contact::end_fraction(
                   overlap, contact::overlap_rate(normal, p.velocity[i], p.velocity[j]), dt_);
}

Status DemStepper::finish_bridges(SimulationState& s) {
  auto& p = s.particles;
  bool merged = false;
  for (std::size_t r = 0; r < ranges_.size(); ++r) {
    const ContactEvents& events = events_[r];
    s.ended_contact_times.insert(s.ended_contact_times.end(), events.ended.begin(),
                                 events.ended.end());
    for (const bridges::Judgement& j : events.judged) s.judged_repulsion.push_back(j.f_rep_max);
    for (const SinterEvent& e : events.sinters) {
      if (p.body[e.i] >= 0 && p.body[e.i] == p.body[e.j]) continue;  // joined earlier this step
      auto m = bodies::merge(s.bodies, p, e.i, e.j);
      if (!m.ok())
        return Error{"sintering spheres " + std::to_string(p.id[e.i]) + " and " +
                     std::to_string(p.id[e.j]) + " at t = " + std::to_string(s.time) +
                     " s: " + m.error().message};
      s.merge_energy_loss += m->energy_lost;
      if (rotation_ == bodies::BodyRotation::kFrozen && m->body >= 0)
        s.merge_energy_loss += bodies::freeze_rotation(s.bodies, p, m->body);
      ++s.sintered_pairs;
      merged = true;
    }
  }
  // The next half kick of the new bodies needs their force and torque.
  if (merged) bodies::gather_forces(s.bodies, p);
  return {};
}

bool DemStepper::integrate_first_half(SimulationState& s) {
  auto& p = s.particles;
  const int n = static_cast<int>(p.size());
  const auto& x_build = s.neighbors.positions_at_build();
  const double outlet = box_hi_.z();
  bool moved_far = x_build.size() != p.size();
  const SphereColumns columns = SphereColumns::of(p);
  if (!moved_far) {
    // The displacement check of the Verlet list rides along with the drift.
    const DriftCheck check{x_build.x.data(), x_build.y.data(), x_build.z.data(),
                           0.25 * s.neighbors.skin() * s.neighbors.skin(), outlet};
#pragma omp parallel num_threads(team_) reduction(|| : moved_far)
    {
      const ThreadShare share = thread_share(n);
      moved_far = sphere_kernels_.first_half(columns, check, share.begin, share.end, dt_);
    }
  } else {
    // No list to check against (before the first build): drift only.
    const DriftCheck none{p.position.x.data(), p.position.y.data(), p.position.z.data(), 1e300,
                          1e300};
    sphere_kernels_.first_half(columns, none, 0, n, dt_);
  }
  if (s.bodies.size() > 0) {
    bodies::initial_integrate(s.bodies, p, dt_, rotation_);
    moved_far = moved_far || s.neighbors.needs_rebuild(p.position);
    for (const Vec3& c : s.bodies.position) moved_far = moved_far || above_outlet(c.z(), outlet);
  }
  return moved_far;
}

void DemStepper::rebuild_neighbors(SimulationState& s) {
  const std::vector<std::int64_t> old_offsets = s.neighbors.offsets();
  const std::vector<std::int32_t> old_neighbors = s.neighbors.neighbors();
  // Spheres above the outlet leave first; the sort then orders the ones that stay.
  std::vector<std::int32_t> new_of_old = remove_elutriated(s, box_hi_.z());
  const std::vector<std::int32_t> sorted = sort_spatially(s);
  if (new_of_old.empty()) {
    new_of_old = sorted;
  } else {
    for (std::int32_t& k : new_of_old)
      if (k >= 0) k = sorted[static_cast<std::size_t>(k)];
  }
  s.neighbors.build(s.particles.position.to_vectors(), s.particles.radius);
  s.pairs.remap(old_offsets, old_neighbors, new_of_old, s.neighbors);
}

std::vector<std::int32_t> DemStepper::sort_spatially(SimulationState& s) const {
  auto& p = s.particles;
  double r_max = 0.0;
  for (double r : p.radius) r_max = std::max(r_max, r);
  const std::vector<std::int32_t> old_of_new = neighbor::spatial_order(
      p.position.to_vectors(), box_lo_, box_hi_, 2.0 * r_max + s.neighbors.skin());
  const std::vector<std::int32_t> new_of_old = neighbor::invert_permutation(old_of_new);
  p.permute(old_of_new);
  s.walls.reorder(old_of_new);  // per-sphere wall history moves with its sphere
  for (auto& member : s.bodies.member_particle) member = new_of_old[member];
  return new_of_old;
}

template <typename Law>
void DemStepper::compute_forces(SimulationState& s) {
  compute_pair_forces<Law>(s, false, false);
  finish_forces_and_integrate<Law>(s, false, nullptr);
}

void DemStepper::update_ranges(const neighbor::VerletList& list) {
  if (ranges_list_builds_ == list.builds() && static_cast<int>(ranges_.size()) == team_ &&
      ranges_entries_ == list.entries() && ranges_particles_ == list.particles())
    return;
  ranges_.assign(team_, ForceRange{});
  for (int r = 0; r < team_; ++r) {
    ForceRange& range = ranges_[r];
    range.begin = range_begin(list, r, team_);
    range.end = range_begin(list, r + 1, team_);
    // Pairs are listed under their lower index, so the range writes to [begin, j_end).
    range.j_end = range.end;
    for (int i = range.begin; i < range.end; ++i)
      for (int j : list.neighbors_of(i)) range.j_end = std::max(range.j_end, j + 1);
  }
  events_.resize(team_);
  batches_.resize(team_);
  for (auto& b : force_buffers_) b.resize(list.particles());
  for (auto& b : torque_buffers_) b.resize(list.particles());
  ranges_list_builds_ = list.builds();
  ranges_entries_ = list.entries();
  ranges_particles_ = list.particles();
}

template <typename Law>
void DemStepper::compute_pair_forces(SimulationState& s, bool advance, bool bridging) {
  if (advance && bridging && bridges_.enabled()) {
    bridges_.refresh_growth_factors(s.particles, team_);
    pair_loop<Law>(s, [&](ContactEvents& e) {
      return BridgeEvents<typename Law::Normal>{e, bridges_, s.particles};
    });
  } else if (advance) {
    pair_loop<Law>(s, [](ContactEvents& e) { return ContactTimeEvents{e}; });
  } else {
    pair_loop<Law>(s, [](ContactEvents&) { return NoContactEvents{}; });
  }
}

template <typename Law>
void DemStepper::update_damping_constants(const SimulationState& s) {
  const auto& list = s.neighbors;
  const auto& p = s.particles;
  if (damping_list_builds_ == list.builds() && wall_damping_.size() == p.size() &&
      pair_damping_.size() == static_cast<std::size_t>(list.entries()))
    return;
  pair_damping_.resize(static_cast<std::size_t>(list.entries()));
  entry_owner_.resize(static_cast<std::size_t>(list.entries()));
  wall_damping_.resize(p.size());
  for (int i = 0; i < list.particles(); ++i) {
    const auto neighbors = list.neighbors_of(i);
    const std::int64_t first = list.offset(i);
    for (std::size_t m = 0; m < neighbors.size(); ++m) {
      const int j = neighbors[m];
      entry_owner_[first + static_cast<std::int64_t>(m)] = i;
      pair_damping_[first + static_cast<std::int64_t>(m)] =
          Law::Damping::pair_constant(pair_coefficients(p.material[i], p.material[j]),
                                      contact::reduced_mass(p.mass[i], p.mass[j]));
    }
  }
  for (std::size_t i = 0; i < p.size(); ++i)
    wall_damping_[i] = Law::Damping::pair_constant(coefficients_.wall(p.material[i]), p.mass[i]);
  damping_list_builds_ = list.builds();
}

template <typename Law, typename MakeHooks>
void DemStepper::pair_loop(SimulationState& s, MakeHooks make_hooks) {
  auto& p = s.particles;
  update_ranges(s.neighbors);
  update_damping_constants<Law>(s);
  const int ranges = static_cast<int>(ranges_.size());
  // One range per thread, but a range's results go to its own buffer whichever thread runs
  // it, so the sums never depend on the scheduling.
#pragma omp parallel for schedule(static, 1) num_threads(team_)
  for (int r = 0; r < ranges; ++r) {
    const ForceRange range = ranges_[r];
    const ForceSink sink = r == 0 ? ForceSink::of(p.force, p.torque)
                                  : ForceSink::of(force_buffers_[r - 1], torque_buffers_[r - 1]);
    events_[r].clear();
    auto hooks = make_hooks(events_[r]);
    for (double* c : {sink.fx, sink.fy, sink.fz, sink.tx, sink.ty, sink.tz})
      std::fill(c + range.begin, c + range.j_end, 0.0);
    if (uniform_)
      range_batched(s, range, hooks, sink, batches_[r]);
    else
      range_one_by_one<Law>(s, range, hooks, sink);
  }
}

template <typename Touching, typename Opened>
void DemStepper::walk_range(SimulationState& s, const ForceRange& range, Touching touching,
                            Opened opened) {
  const auto& p = s.particles;
  const auto& list = s.neighbors;
  auto& h = s.pairs;
  const double* x = p.position.x.data();
  const double* y = p.position.y.data();
  const double* z = p.position.z.data();
  for (int i = range.begin; i < range.end; ++i) {
    const double xi = x[i], yi = y[i], zi = z[i];
    const double ri = p.radius[i];
    const int body_i = p.body[i];
    const auto neighbors = list.neighbors_of(i);
    const std::int64_t first = list.offset(i);
    for (std::size_t m = 0; m < neighbors.size(); ++m) {
      const int j = neighbors[m];
      const std::int64_t k = first + static_cast<std::int64_t>(m);
      const Vec3 d(x[j] - xi, y[j] - yi, z[j] - zi);
      const double sum_r = ri + p.radius[j];
      const double dist2 = d.squaredNorm();
      const bool same_body = body_i >= 0 && body_i == p.body[j];
      if (dist2 < sum_r * sum_r && !same_body) {
        touching(i, j, k, d, sum_r, dist2);
      } else if (h.touching[k]) {
        if (same_body)
          h.clear(k);  // no event: the pair is inside one agglomerate
        else
          opened(i, j, k);
      }
    }
  }
}

template <typename Law, typename Hooks>
void DemStepper::range_one_by_one(SimulationState& s, const ForceRange& range, Hooks& hooks,
                                  const ForceSink& sink) {
  const auto& p = s.particles;
  auto& h = s.pairs;
  const double* damping = pair_damping_.data();
  const auto touching = [&](int i, int j, std::int64_t k, const Vec3& d, double sum_r,
                            double dist2) {
    const double ri = p.radius[i];
    const double inv_dist = 1.0 / std::sqrt(dist2);
    const double dist = dist2 * inv_dist;
    const Vec3 normal = d * inv_dist;
    const double overlap = sum_r - dist;
    const double r_eff = contact::reduced_radius(ri, p.radius[j]);
    const contact::PairCoefficients& c = pair_coefficients(p.material[i], p.material[j]);
    const contact::ContactForce f_c = contact::pair_contact<Law>(
        c, normal, overlap, ri, p.radius[j], p.velocity[i], p.velocity[j], p.angular_velocity[i],
        p.angular_velocity[j], damping[k], r_eff, dt_, h.shear[k]);
    // A contact that began in this step counts only its share of it (contact_timing.h).
    const double in_contact =
        h.touching[k] ? dt_ : time_after_onset(overlap, normal, p.velocity[i], p.velocity[j]);
    h.touching[k] = 1;
    h.contact_time[k] += in_contact;
    // A bridge pulls i towards j (the normal points from i to j).
    const Vec3 f =
        f_c.force_on_i + hooks.on_contact(h, k, i, j, overlap, in_contact, c, r_eff) * normal;
    sink.add(i, j, f, f_c.torque_on_i, f_c.torque_on_j);
  };
  const auto opened = [&](int i, int j, std::int64_t k) {
    hooks.on_open(h, k, i, j, pair_coefficients(p.material[i], p.material[j]),
                  contact::reduced_radius(p.radius[i], p.radius[j]), time_before_opening(p, i, j));
    h.clear(k);
  };
  walk_range(s, range, touching, opened);
}

template <typename Hooks>
void DemStepper::range_batched(SimulationState& s, const ForceRange& range, Hooks& hooks,
                               const ForceSink& sink, PairBatch& b) {
  const auto& p = s.particles;
  const auto& list = s.neighbors;
  auto& h = s.pairs;
  const contact::PairCoefficients& c = *uniform_;
  const std::int32_t* owner = entry_owner_.data();
  const std::int32_t* partner = list.neighbors().data();
  // What the list asks of the step, in list order: a touching pair (its slot in the batch) or
  // a pair that opened (slot −1). Handled in that order, so the forces and the hooks' events
  // come out exactly as from the one-by-one loop.
  constexpr int kMaxPending = 2 * PairBatch::kCapacity;
  std::int64_t pending_k[kMaxPending];
  int pending_slot[kMaxPending];
  bool pending_fresh[kMaxPending];  // a touching pair whose contact began in this step
  int n_pending = 0, n_batch = 0;
  const auto load_batch = [&] {
    const double* radius = p.radius.data();
    const Vec3Column& v = p.velocity;
    const Vec3Column& w = p.angular_velocity;
    const double* damping = pair_damping_.data();
    const double* shear = h.shear.data()->data();
    const auto load = [](const Vec3Column& from, int i, double* x, double* y, double* z, int t) {
      x[t] = from.x[i];
      y[t] = from.y[i];
      z[t] = from.z[i];
    };
    for (int t = 0; t < n_batch; ++t) {
      const int i = b.i[t], j = b.j[t];
      const std::int64_t k = b.k[t];
      b.r_i[t] = radius[i];
      b.r_j[t] = radius[j];
      load(v, i, b.v_ix, b.v_iy, b.v_iz, t);
      load(v, j, b.v_jx, b.v_jy, b.v_jz, t);
      load(w, i, b.w_ix, b.w_iy, b.w_iz, t);
      load(w, j, b.w_jx, b.w_jy, b.w_jz, t);
      b.damping[t] = damping[k];
      b.sx[t] = shear[3 * k];
      b.sy[t] = shear[3 * k + 1];
      b.sz[t] = shear[3 * k + 2];
    }
  };
  const auto flush = [&] {
    load_batch();
    batch_kernel_(law_, c, b, n_batch, dt_);
    for (int q = 0; q < n_pending; ++q) {
      const std::int64_t k = pending_k[q];
      const int i = owner[k], j = partner[k];
      const int t = pending_slot[q];
      if (t < 0) {
        hooks.on_open(h, k, i, j, c, contact::reduced_radius(p.radius[i], p.radius[j]),
                      time_before_opening(p, i, j));
        h.clear(k);
        continue;
      }
      h.shear[k] = Vec3(b.sx[t], b.sy[t], b.sz[t]);
      Vec3 f(b.fx[t], b.fy[t], b.fz[t]);
      const Vec3 normal(b.nx[t], b.ny[t], b.nz[t]);
      // A contact that began in this step counts only its share of it (contact_timing.h).
      double in_contact = dt_;
      if (pending_fresh[q]) {
        in_contact = time_after_onset(b.overlap[t], normal, Vec3(b.v_ix[t], b.v_iy[t], b.v_iz[t]),
                                      Vec3(b.v_jx[t], b.v_jy[t], b.v_jz[t]));
        h.contact_time[k] = in_contact;
      }
      // A bridge pulls i towards j (the normal points from i to j).
      if constexpr (Hooks::kPulls)
        f += hooks.on_contact(h, k, i, j, b.overlap[t], in_contact, c, b.r_eff[t]) * normal;
      sink.add(i, j, f, Vec3(b.t_ix[t], b.t_iy[t], b.t_iz[t]),
               Vec3(b.t_jx[t], b.t_jy[t], b.t_jz[t]));
    }
    n_pending = n_batch = 0;
  };
  // One pass over the range's entries with no branch on whether a pair touches (it would be
  // mispredicted half the time): every entry is written into the next free slot, which only a
  // touching pair keeps.
  const double* x = p.position.x.data();
  const double* y = p.position.y.data();
  const double* z = p.position.z.data();
  const double* radius = p.radius.data();
  const std::int32_t* body = p.body.data();
  std::uint8_t* touching = h.touching.data();
  double* contact_time = h.contact_time.data();
  const double dt = dt_;
  const std::int64_t k_end = list.offset(range.end);
  for (std::int64_t k = list.offset(range.begin); k < k_end; ++k) {
    const int i = owner[k], j = partner[k];
    const double dx = x[j] - x[i], dy = y[j] - y[i], dz = z[j] - z[i];
    const double sum_r = radius[i] + radius[j];
    const double dist2 = dx * dx + dy * dy + dz * dz;
    const bool same_body = (body[i] >= 0) & (body[i] == body[j]);
    const bool touch = (dist2 < sum_r * sum_r) & !same_body;
    const bool was_touching = touching[k] != 0;
    b.i[n_batch] = i;
    b.j[n_batch] = j;
    b.k[n_batch] = k;
    b.dx[n_batch] = dx;
    b.dy[n_batch] = dy;
    b.dz[n_batch] = dz;
    b.sum_r[n_batch] = sum_r;
    pending_k[n_pending] = k;
    pending_slot[n_pending] = touch ? n_batch : -1;
    pending_fresh[n_pending] = touch & !was_touching;
    const bool opened = !touch & was_touching & !same_body;
    n_batch += touch;
    n_pending += touch | opened;
    if (same_body & was_touching) h.clear(k);  // no event: the pair is inside one agglomerate
    // The contact's state before the hooks see it; a pair that opened keeps its time for them,
    // and the flush gives a contact that began in this step its share of the step.
    touching[k] = touch | opened;
    contact_time[k] += (touch & was_touching) ? dt : 0.0;
    if (n_batch == PairBatch::kCapacity || n_pending == kMaxPending) flush();
  }
  if (n_pending > 0) flush();
}

template <typename Law>
void DemStepper::finish_forces_and_integrate(SimulationState& s, bool kick,
                                             ParticleForcing* forcing) {
  auto& p = s.particles;
  const int n = static_cast<int>(p.size());
  const int ranges = static_cast<int>(ranges_.size());
  const int main_end = ranges > 0 ? ranges_[0].j_end : 0;
  // The plates as one pass each where one coefficient set serves every sphere (plate_walls.h).
  const bool plate_passes = coefficients_.materials() == 1;
  const SphereColumns columns = SphereColumns::of(p);
#pragma omp parallel num_threads(team_)
  {
    // Each pass touches only the thread's own spheres: no barrier between them. Per sphere the
    // sums come in the order of the one-sphere-at-a-time loop: pairs, each wall, gravity.
    const ThreadShare share = thread_share(n);
    // Range 0 wrote into the store itself up to its j_end; the others into their buffers.
    const int unwritten = std::max(share.begin, main_end);
    for (Column* c : {&p.force.x, &p.force.y, &p.force.z, &p.torque.x, &p.torque.y, &p.torque.z})
      if (unwritten < share.end) std::fill(c->begin() + unwritten, c->begin() + share.end, 0.0);
    for (int r = 1; r < ranges; ++r) {
      const int begin = std::max(share.begin, ranges_[r].begin);
      const int end = std::min(share.end, ranges_[r].j_end);
      for (int k = 0; k < 3; ++k) {
        double* f = p.force.component(k);
        double* tq = p.torque.component(k);
        const double* bf = force_buffers_[r - 1].component(k);
        const double* bt = torque_buffers_[r - 1].component(k);
        for (int i = begin; i < end; ++i) {
          f[i] += bf[i];
          tq[i] += bt[i];
        }
      }
    }
    for (int w = 0; w < walls_.count; ++w) {
      if (plate_passes && walls_.walls[w].axis == 1) {
        Vec3Column& shear = s.walls.shear[walls_.slot[w]];
        const PlateSpheres spheres{columns,        wall_damping_.data(),
                                   shear.x.data(), shear.y.data(),
                                   shear.z.data(), s.walls.touching[walls_.slot[w]].data(),
                                   share.begin,    share.end};
        plate_kernel_(law_, coefficients_.wall(0), walls_.walls[w], spheres, dt_);
      } else
        add_wall_forces<Law>(s, w, share.begin, share.end);
    }
    // Free spheres take their second half kick here; members wait for their body.
    sphere_kernels_.gravity_and_kick(columns, gravity_.data(), kick && !forcing, share.begin,
                                     share.end, dt_);
  }
  if (forcing) {
    forcing->add_forces(p);
    if (kick) kick_free_spheres(s);
  }
  if (s.bodies.size() > 0) {
    bodies::gather_forces(s.bodies, p);
    if (kick) bodies::final_integrate(s.bodies, p, dt_, rotation_);
  }
}

void DemStepper::kick_free_spheres(SimulationState& s) {
  const int n = static_cast<int>(s.particles.size());
  const SphereColumns columns = SphereColumns::of(s.particles);
#pragma omp parallel num_threads(team_)
  {
    const ThreadShare share = thread_share(n);
    sphere_kernels_.kick(columns, share.begin, share.end, dt_);
  }
}

template <typename Law>
void DemStepper::add_wall_forces(SimulationState& s, int w, int begin, int end) const {
  auto& p = s.particles;
  const contact::Wall& wall = walls_.walls[w];
  const int axis = wall.axis;
  const int slot = walls_.slot[w];
  std::vector<std::uint8_t>& touching = s.walls.touching[slot];
  const double* c_axis = p.position.component(axis);
  // First the few spheres that touch the wall or just left it, found without a branch per
  // sphere (a mispredicted test cost more than the contacts), then those one at a time.
  constexpr int kBlock = 256;
  int candidates[kBlock];
  for (int block = begin; block < end; block += kBlock) {
    const int block_end = std::min(end, block + kBlock);
    int n = 0;
    for (int i = block; i < block_end; ++i) {
      candidates[n] = i;
      n += (contact::wall_overlap(wall, c_axis[i], p.radius[i]) > 0.0) | (touching[i] != 0);
    }
    for (int q = 0; q < n; ++q) add_wall_contact<Law>(s, w, candidates[q]);
  }
}

template <typename Law>
void DemStepper::add_wall_contact(SimulationState& s, int w, int i) const {
  auto& p = s.particles;
  const contact::Wall& wall = walls_.walls[w];
  const int axis = wall.axis;
  const int slot = walls_.slot[w];
  std::vector<std::uint8_t>& touching = s.walls.touching[slot];
  const double r = p.radius[i];
  const double overlap = contact::wall_overlap(wall, p.position.component(axis)[i], r);
  if (overlap <= 0.0) {
    if (touching[i]) s.walls.clear(slot, i);
    return;
  }
  const contact::PairCoefficients& c = coefficients_.wall(p.material[i]);
  const Vec3 v = p.velocity[i];
  const Vec3 omega = p.angular_velocity[i];
  Vec3 shear = s.walls.shear[slot][i];
  Vec3 f = p.force[i];
  Vec3 tq = p.torque[i];
  const double damping = wall_damping_[i];
  switch (axis) {
    case 0:
      contact::plane_contact<Law, 0>(c, wall.outward, overlap, r, damping, v, omega, dt_, shear, f,
                                     tq);
      break;
    case 1:
      contact::plane_contact<Law, 1>(c, wall.outward, overlap, r, damping, v, omega, dt_, shear, f,
                                     tq);
      break;
    default:
      contact::plane_contact<Law, 2>(c, wall.outward, overlap, r, damping, v, omega, dt_, shear, f,
                                     tq);
      break;
  }
  s.walls.shear[slot][i] = shear;
  touching[i] = 1;
  p.force[i] = f;
  p.torque[i] = tq;
}

}  // namespace hotbed::sim
