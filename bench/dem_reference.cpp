// DEM throughput on the peers' reference bed (shared/bench/README.md): 5000 spheres read from
// a LAMMPS data file, kn = 800 N/m, e = 0.9, μ = 0.3, kt = 2/7 kn, no tangential dashpot,
// dt = 5e-7 s, five walls, gravity, skin 1e-4 m; the bed is the data file's box. Times the stepping
// loop only (as LAMMPS' "Loop time") and prints: hotbed <phase> <threads> <particle_steps_per_s>
// plus, on stderr, neighbour builds and contacts per particle for comparison with the peers,
// and a digest of the final positions and velocities (equal digests: bit-identical runs).
//
// usage: dem_reference PHASE DATA_FILE STEPS THREADS

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "hotbed/core/sha256.h"
#include "hotbed/core/timer.h"
#include "hotbed/particles/insertion.h"
#include "hotbed/particles/particle_file.h"
#include "hotbed/sim/dem_stepper.h"
#include "hotbed/sim/run.h"
#include "hotbed/stats/frame_stats.h"

using namespace hotbed;

namespace {

// First 16 hex digits of the SHA-256 of the positions and velocities in sphere-id order.
std::string state_digest(const sim::SimulationState& s) {
  const auto& p = s.particles;
  std::vector<std::size_t> by_id(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) by_id[k] = k;
  std::sort(by_id.begin(), by_id.end(),
            [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  Sha256 hash;
  for (std::size_t k : by_id) {
    hash.update({reinterpret_cast<const char*>(p.position[k].data()), 3 * sizeof(double)});
    hash.update({reinterpret_cast<const char*>(p.velocity[k].data()), 3 * sizeof(double)});
  }
  return hash.hex().substr(0, 16);
}

// The process's peak resident memory [bytes] (VmHWM), for the memory per sphere.
long long peak_rss_bytes() {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return -1;
  char line[256];
  long long kib = -1;
  while (std::fgets(line, sizeof line, f))
    if (std::sscanf(line, "VmHWM: %lld kB", &kib) == 1) break;
  std::fclose(f);
  return kib < 0 ? -1 : kib * 1024;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s PHASE DATA_FILE STEPS THREADS\n", argv[0]);
    return 2;
  }
  const std::string phase = argv[1];
  const long steps = std::strtol(argv[3], nullptr, 10);
  const int threads = sim::resolve_threads(std::atoi(argv[4]));

  params::CaseParams p;
  p.gas.enabled = p.energy.enabled = p.bridges.enabled = p.settling.enabled = false;
  p.contact.tangential_damping_ratio = 0.0;
  p.insertion.kind = params::InsertionKind::kFile;
  p.insertion.file = argv[2];
  // The bed is the data file's box (the growth benchmark widens it); the walls sit on it.
  if (auto file = particles::read_particle_file(p.insertion.file); file && file->box_high) {
    p.geometry.width = file->box_high->x();
    p.geometry.thickness = file->box_high->y();
    p.geometry.height = file->box_high->z();
  }
  sim::SimulationState s(Vec3::Zero(),
                         Vec3(p.geometry.width, p.geometry.thickness, p.geometry.height),
                         p.numerics.neighbor_skin);
  if (Status st = particles::insert_particles(p, s.particles, ""); !st.ok()) {
    std::fprintf(stderr, "%s\n", st.error().to_string().c_str());
    return 1;
  }
  sim::DemStepper stepper(p, threads);
  stepper.prepare(s);
  const auto builds_before = s.neighbors.builds();
  WallTimer timer;
  for (long k = 0; k < steps; ++k) stepper.step(s);
  const double seconds = timer.seconds();
  const auto frame = stats::compute_frame_stats(s.particles, s.pairs, s.walls, 2);
  const double n = static_cast<double>(s.particles.size());
  std::printf("hotbed %s %d %.0f\n", phase.c_str(), threads, n * steps / seconds);
  std::fprintf(
      stderr,
      "# hotbed %s threads=%d loop=%.3fs builds=%lld contacts/particle=%.3f "
      "wall contacts/particle=%.3f peak_rss=%lld state=%s\n",
      phase.c_str(), threads, seconds, static_cast<long long>(s.neighbors.builds() - builds_before),
      2.0 * frame.contacts / n, frame.wall_contacts / n, peak_rss_bytes(), state_digest(s).c_str());
  return 0;
}
