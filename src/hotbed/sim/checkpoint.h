#pragma once
// checkpoint.h5: every evolving quantity of a run (DESIGN.md §3), so that a restart reproduces
// the uninterrupted run bit for bit for the same thread count. Layout:
//   /           attrs: hotbed_version, case_json, threads, step, time, frames_written,
//                      snapshots_written, merge_energy_loss, sintered_pairs, the energy
//                      ledger (energy_inflow_j, energy_outflow_j, energy_to_particles_j) and
//                      the enthalpies at gas-on (gas_/particle_enthalpy_start_j)
//   /particles/ one dataset per ParticleStore field
//   /bodies/    one dataset per BodyStore field
//   /neighbors/ offsets, neighbors, positions_at_build (the Verlet list as built)
//   /pairs/     PairHistory fields, aligned with /neighbors/neighbors
//   /walls/     shear (n·5 × 3), touching
//   /pending/   ended_contact_times, judged_repulsion: what the next stats
//               frame's distributions will count (since the last frame)
//   /elutriated/ id, material, time, mass, temperature of each sphere that left through the
//               open top (absent in older checkpoints: none left)
//   /gas/       with gas: u, w, pressure, voidage, voidage_old, temperature (attrs nx, nz)
// The file is written beside its final name and renamed, so a crash mid-write leaves the
// previous checkpoint intact.

#include <filesystem>
#include <string>

#include "hotbed/core/error.h"
#include "hotbed/sim/simulation_state.h"

namespace hotbed::sim {

/// Metadata stored with the state.
struct CheckpointInfo {
  std::string case_json;
  int threads = 1;
};

Status write_checkpoint(const std::filesystem::path& path, SimulationState& state,
                        const CheckpointInfo& info);

/// The case a checkpoint was written by (its root attribute case_json), without loading it.
Result<std::string> checkpoint_case_json(const std::filesystem::path& path);

/// The hotbed version that wrote the checkpoint at `path` (its hotbed_version attribute).
Result<std::string> checkpoint_version(const std::filesystem::path& path);

/// Loads a checkpoint into `state` (whose neighbour-list box and skin come from the case).
Result<CheckpointInfo> read_checkpoint(const std::filesystem::path& path, SimulationState& state);

}  // namespace hotbed::sim
