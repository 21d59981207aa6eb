#pragma once
// One DEM time step: velocity Verlet for free spheres and rigid agglomerates with
// contact forces from the Verlet list, wall contacts and gravity (DESIGN.md §2 step 3).
//
//   v(t+½Δt) = v(t) + ½Δt F(t)/m;  x(t+Δt) = x(t) + Δt v(t+½Δt);  ω likewise with T/I
//   F(t+Δt) from the new positions and the half-step velocities
//   v(t+Δt) = v(t+½Δt) + ½Δt F(t+Δt)/m
//
// Contacts follow the case's contact law (contact/law_registry.h), chosen once: the force
// passes are templates over the law, called through contact::with_law each step.
// Forces are accumulated per thread into private buffers over balanced ranges of the half
// list and summed in thread order, so results depend on the thread count but never on the
// scheduling. The passes over the spheres (walls, kicks, drift) are vector kernels over the
// store's columns (sphere_passes.h, plate_walls.h), each thread on its own share of spheres.

#include <cstdint>
#include <vector>

#include "hotbed/bodies/rigid_integration.h"
#include "hotbed/contact/law_registry.h"
#include "hotbed/contact/pair_coefficients.h"
#include "hotbed/contact/walls.h"
#include "hotbed/core/error.h"
#include "hotbed/core/vec3.h"
#include "hotbed/params/case_params.h"
#include "hotbed/sim/bridge_contacts.h"
#include "hotbed/sim/contact_hooks.h"
#include "hotbed/sim/pair_batch.h"
#include "hotbed/sim/plate_walls.h"
#include "hotbed/sim/simulation_state.h"
#include "hotbed/sim/sphere_passes.h"

namespace hotbed::sim {

/// Forces on the spheres that do not come from contacts or gravity (the gas drag), added into
/// ParticleStore::force once per step after the contact forces and before the second half kick,
/// so they see the same positions and half-step velocities as the contact damping does.
class ParticleForcing {
 public:
  virtual ~ParticleForcing() = default;
  virtual void add_forces(particles::ParticleStore& p) = 0;
};

class DemStepper {
 public:
  /// The case must have passed params::validate() (its contact law is known and compatible).
  DemStepper(const params::CaseParams& p, int threads);

  /// Builds the neighbour list and the forces of the current positions (before the first step).
  void prepare(SimulationState& s);
  /// Advances one DEM step; `forcing`, when given, adds its forces to this step's. With solid
  /// bridges and `bridging`, the bridges grow and are judged, and the pairs judged sintered in
  /// the step are merged into one body at its end; an Error only for a merge that fails (a bug,
  /// not physics), the step itself being done.
  Status step(SimulationState& s, ParticleForcing* forcing = nullptr, bool bridging = true);

  /// Threads worth using for `particles` spheres: below kMinParticlesPerThread spheres per
  /// thread the synchronisation of a step costs more than the thread saves. A pure function of
  /// the case and the request, so runs stay reproducible.
  static int threads_for(std::size_t particles, int requested);
  static constexpr std::size_t kMinParticlesPerThread = 1000;

  /// f_coh = π x² σ [N] of every touching contact with a bridge, in list order.
  std::vector<double> bridge_cohesion(const SimulationState& s) const;

  double time_step() const { return dt_; }
  /// Whether bodies rotate (agglomerates.frozen_rotation).
  bodies::BodyRotation rotation() const { return rotation_; }
  /// The instruction set of the vector kernels (isa.h).
  Isa isa() const { return isa_; }
  int threads() const { return threads_; }

 private:
  /// Where a range adds its pair forces: the store's force and torque columns (range 0) or
  /// the range's own buffers.
  struct ForceSink {
    double *fx, *fy, *fz, *tx, *ty, *tz;
    static ForceSink of(Vec3Column& force, Vec3Column& torque);
    /// Adds a pair's force on i (j gets its negative) and the torques about each centre.
    void add(int i, int j, const Vec3& f, const Vec3& torque_i, const Vec3& torque_j) const;
  };
  // The half list cut into one range of spheres per thread, with equal numbers of entries.
  struct ForceRange {
    int begin = 0, end = 0;  ///< spheres i of the range
    int j_end = 0;           ///< one past the highest sphere the range writes to
  };
  /// Half kick and drift of every sphere and body; true when the Verlet list needs a rebuild.
  bool integrate_first_half(SimulationState& s);
  /// Sorts the spheres spatially, then rebuilds the list and carries the pair history over.
  void rebuild_neighbors(SimulationState& s);
  /// Reorders the spheres (and everything indexed by sphere); returns new_of_old.
  std::vector<std::int32_t> sort_spatially(SimulationState& s) const;
  /// Pair, wall and gravity forces for the current positions (no kick, no history change
  /// that lasts, no bridges).
  template <typename Law>
  void compute_forces(SimulationState& s);
  /// Sphere–sphere forces; `advance` (a real step) records the contacts that ended and, with
  /// `bridging`, grows and judges the bridges: it picks the hook set of contact_hooks.h.
  template <typename Law>
  void compute_pair_forces(SimulationState& s, bool advance, bool bridging);
  /// The half-list loop over every range, with one hook set per range: batched (pair_batch.h)
  /// when one material pair serves every contact, else one contact at a time.
  template <typename Law, typename MakeHooks>
  void pair_loop(SimulationState& s, MakeHooks make_hooks);
  /// Walks one range's half list sphere by sphere (the one-by-one loop):
  /// touching(i, j, k, d, r_i + r_j, |d|²) for each pair in contact; opened(i, j, k) for a pair
  /// that touched and no longer does (its history still there); a pair inside one body is
  /// cleared without either.
  template <typename Touching, typename Opened>
  void walk_range(SimulationState& s, const ForceRange& range, Touching touching, Opened opened);
  /// One range's contacts one at a time, any number of materials.
  template <typename Law, typename Hooks>
  void range_one_by_one(SimulationState& s, const ForceRange& range, Hooks& hooks,
                        const ForceSink& sink);
  /// One range's contacts in batches of the uniform material pair: a branch-free walk of the
  /// range's entries through the owner and partner columns, then the batch (pair_batch.h).
  template <typename Hooks>
  void range_batched(SimulationState& s, const ForceRange& range, Hooks& hooks,
                     const ForceSink& sink, PairBatch& batch);
  /// The share of the step [s] that a pair first seen touching at `overlap` [m] along `normal`
  /// (from i to j), with velocities v_i, v_j [m/s], has been in contact (contact_timing.h
  /// onset_fraction).
  double time_after_onset(double overlap, const Vec3& normal, const Vec3& v_i,
                          const Vec3& v_j) const;
  /// The share of the step [s] that the pair i, j, which has just stopped touching, was still
  /// in contact (contact/contact_timing.h end_fraction).
  double time_before_opening(const particles::ParticleStore& p, int i, int j) const;
  /// Hands the step's judged contacts to the state and merges the sintered pairs.
  Status finish_bridges(SimulationState& s);
  /// Sums the thread buffers, adds walls, gravity and `forcing`, and with `kick` the second
  /// half kick.
  template <typename Law>
  void finish_forces_and_integrate(SimulationState& s, bool kick, ParticleForcing* forcing);
  /// The second half kick of the free spheres.
  void kick_free_spheres(SimulationState& s);
  /// Adds the contacts of spheres [begin, end) with wall w of the set, one sphere at a time
  /// (the side walls and the distributor, which few spheres touch; all walls with several
  /// materials).
  template <typename Law>
  void add_wall_forces(SimulationState& s, int w, int begin, int end) const;
  /// The contact of sphere i with wall w, or the end of it.
  template <typename Law>
  void add_wall_contact(SimulationState& s, int w, int i) const;
  /// The owner column of the list entries, the damping constants of every entry and of every
  /// sphere against the walls (Law::Damping::pair_constant), recomputed after each list build.
  template <typename Law>
  void update_damping_constants(const SimulationState& s);
  /// The coefficients of the pair of materials (a, b).
  const contact::PairCoefficients& pair_coefficients(int a, int b) const {
    return uniform_ ? *uniform_ : coefficients_.pair(a, b);
  }

  contact::LawChoice law_;
  Isa isa_;
  contact::CoefficientTable coefficients_;
  const contact::PairCoefficients* uniform_ = nullptr;  ///< the only pair of a one-material case
  BridgeContacts bridges_;
  contact::WallSet walls_;
  Vec3 gravity_;
  double dt_;
  bodies::BodyRotation rotation_;  ///< frozen: the translation-only agglomerate model
  Vec3 box_lo_, box_hi_;
  int threads_;   ///< requested
  int team_ = 1;  ///< used for the current particle count
  void update_ranges(const neighbor::VerletList& list);
  std::vector<ForceRange> ranges_;
  std::int64_t ranges_list_builds_ = -1, ranges_entries_ = -1;
  int ranges_particles_ = -1;
  // Force and torque buffers of ranges 1..T−1; range 0 writes into the particle store.
  std::vector<Vec3Column> force_buffers_;
  std::vector<Vec3Column> torque_buffers_;
  // What each range saw this step: contacts that ended (their duration [s]), bridges judged,
  // pairs to sinter; handed to the state in range order (deterministic).
  std::vector<ContactEvents> events_;
  std::vector<PairBatch> batches_;    ///< one per range
  PairBatchKernel batch_kernel_;      ///< for the ISA chosen at construction
  PlateWallKernel plate_kernel_;      ///< likewise
  SpherePassKernels sphere_kernels_;  ///< likewise
  // The half list as index columns beside the list's partners (VerletList::neighbors): the
  // owner i of each entry, and the entry's damping constant.
  std::vector<std::int32_t> entry_owner_;
  std::vector<double> pair_damping_;  ///< per list entry
  std::vector<double> wall_damping_;  ///< per sphere
  std::int64_t damping_list_builds_ = -1;
};

}  // namespace hotbed::sim
