#pragma once
// Plain parameter structs for one case, in SI units (temperatures in K). Built once from the
// case file by case::to_params(), checked by params::validate(), read by every engine part.
// Defaults are the `paper` preset of PHYSICS.md §1; each part can be switched off.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hotbed/core/vec3.h"

namespace hotbed::params {

/// A particle material (PHYSICS.md §1, §5).
struct MaterialParams {
  std::string name = "polyethylene";
  double density = 920.0;                 ///< [kg/m³]
  double heat_capacity = 2010.0;          ///< [J/(kg K)]
  double tensile_strength = 30e6;         ///< σ [Pa], bridge tensile strength
  double surface_tension = 0.0275;        ///< γ [N/m]
  double softening_temperature = 368.15;  ///< T_soft [K]; bridges grow only above it
  double viscosity_prefactor = 9.18e-17;  ///< μ0 [Pa s] in μ_p = μ0 exp(Es/(R T))
  double activation_energy = 162.4e3;     ///< Es [J/mol]
  // Elastic constants, read by the Hertz normal and Mindlin tangential sub-models only
  // (PHYSICS.md §2a); polyethylene (LDPE) values.
  double youngs_modulus = 2.0e8;  ///< E [Pa]
  double poisson_ratio = 0.4;     ///< ν [-]
};

/// One species of the random insertion: `count` spheres of one diameter and material.
struct SpeciesParams {
  int count = 0;
  double diameter = 1e-3;       ///< [m]
  int material = 0;             ///< index into CaseParams::materials
  double temperature = 368.15;  ///< initial temperature [K]
};

/// One explicitly placed particle.
struct ExplicitParticle {
  Vec3 position = Vec3::Zero();          ///< [m]
  Vec3 velocity = Vec3::Zero();          ///< [m/s]
  Vec3 angular_velocity = Vec3::Zero();  ///< [rad/s]
  double diameter = 1e-3;                ///< [m]
  double temperature = 368.15;           ///< [K]
  int material = 0;
};

enum class InsertionKind { kRandom, kExplicit, kFile };

/// How particles enter the case (DESIGN.md §2).
struct InsertionParams {
  InsertionKind kind = InsertionKind::kRandom;
  // random: non-overlapping placement in an axis-aligned region
  std::vector<SpeciesParams> species;
  Vec3 region_min = Vec3::Zero();  ///< [m]; defaults to the bed
  Vec3 region_max = Vec3::Zero();  ///< [m]; zero box means "the whole bed"
  int max_attempts_per_particle = 10000;
  // explicit list
  std::vector<ExplicitParticle> particles;
  // file: CSV or LAMMPS `atom_style sphere` data
  std::string file;
  /// The file's text when the case carries it (a job on a server); then `file` only names it.
  std::string file_content;
  double file_temperature = 368.15;     ///< [K] for files without temperatures
  std::vector<int> file_type_material;  ///< LAMMPS atom type (1-based) → material; empty: all 0
};

/// The spheres an insertion describes: species counts or explicit particles; −1 for a particle
/// file, whose count is known only once it is read.
inline long long described_particles(const InsertionParams& insertion) {
  if (insertion.kind == InsertionKind::kExplicit)
    return static_cast<long long>(insertion.particles.size());
  if (insertion.kind == InsertionKind::kFile) return -1;
  long long total = 0;
  for (const SpeciesParams& s : insertion.species) total += s.count;
  return total;
}

/// Which of the bed's five walls exist. The top is open.
struct WallsParams {
  bool x_low = true, x_high = true;  ///< side walls x = 0 and x = width
  bool y_low = true, y_high = true;  ///< front and back plates y = 0 and y = thickness
  bool bottom = true;                ///< distributor plate z = 0
};

/// The rectangular bed (PHYSICS.md §1).
struct GeometryParams {
  double width = 0.06;       ///< x [m]
  double thickness = 0.001;  ///< y [m]
  double height = 0.24;      ///< z [m]
  WallsParams walls;
};

/// Soft-sphere contact law (PHYSICS.md §2, §2a): three sub-models by registry keyword
/// (contact/law_registry.h) and their coefficients.
struct ContactParams {
  std::string normal_model = "linear";              ///< "linear" | "hertz"
  std::string damping_model = "linear";             ///< "linear" | "tsuji"
  std::string tangential_model = "linear_history";  ///< "linear_history" | "mindlin"
  double normal_stiffness = 800.0;                  ///< kn [N/m]
  double restitution = 0.9;                         ///< e, (0, 1]
  double friction = 0.3;                            ///< μ sliding friction [-]
  double tangential_stiffness_ratio = 2.0 / 7.0;    ///< kt / kn
  double tangential_damping_ratio = 0.5;            ///< η_t / η_n
  double wall_friction = 0.3;                       ///< μ for sphere–wall contacts
  /// Walls' elastic constants for Hertz–Mindlin [Pa], [-]; absent: each sphere's own material.
  std::optional<double> wall_youngs_modulus;
  std::optional<double> wall_poisson_ratio;
  /// Largest normal impact speed expected [m/s]: the Hertz contact time shrinks with it.
  double expected_impact_speed = 1.0;
};

struct GravityParams {
  bool enabled = true;
  Vec3 acceleration{0.0, 0.0, -9.81};  ///< g [m/s²]
};

enum class DragModel { kGidaspow, kHuilinGidaspow };
enum class SideWallCondition { kNoSlip, kFreeSlip };
enum class GasProperties { kTable, kPhysicalAir };
/// How the spheres' voidage is taken: over the slab between the plates, or as the 3-D voidage
/// of the monolayer (coupling/monolayer_voidage.h).
enum class VoidageModel { kSlab, kMonolayer3D };

/// A jet through part of the distributor for a while (gas/inlet_jet.h): the way a single
/// bubble is injected into a bed held at minimum fluidization.
struct InletJetParams {
  bool enabled = false;
  double x = 0.0, y = 0.0;  ///< orifice centre on the distributor [m]
  double width = 0.0;       ///< orifice side [m]: |x − x_c| ≤ w/2 (and |y − y_c| ≤ w/2)
  double velocity = 0.0;    ///< superficial velocity through the orifice [m/s]
  double start = 0.0;       ///< [s] after gas-on
  double duration = 0.0;    ///< [s]
};

/// Volume-averaged gas (PHYSICS.md §3); solved by the gas module.
struct GasParams {
  bool enabled = true;
  GasProperties properties = GasProperties::kTable;
  double viscosity = 1.85e-5;         ///< μ_g [Pa s] (table value)
  double conductivity = 0.029;        ///< k_g [W/(m K)]
  double heat_capacity = 1.8e3;       ///< cp_g [J/(kg K)]
  double density = 0.0;               ///< ρ_g [kg/m³]; 0: ideal gas at inlet T and pressure
  double molar_mass = 0.028965;       ///< [kg/mol] for the ideal-gas density
  double outlet_pressure = 101325.0;  ///< [Pa]
  double inlet_superficial_velocity = 0.75;  ///< U [m/s]
  double inlet_velocity_ramp = 0.0;   ///< t_ramp [s]: U rises from 0 over this (gas/inlet_ramp.h)
  double inlet_temperature = 383.15;  ///< [K]
  int cells_x = 20;
  int cells_y = 1;  ///< 1: one cell through the thickness, the bed one sphere thick
  int cells_z = 80;
  DragModel drag = DragModel::kGidaspow;
  SideWallCondition side_walls = SideWallCondition::kNoSlip;  ///< x = 0 and x = width
  /// y = 0 and y = thickness, for cells_y > 1; with one cell through the thickness the plates
  /// exert no friction on the gas (gas/gas_solver.h).
  SideWallCondition front_back_walls = SideWallCondition::kNoSlip;
  VoidageModel voidage_model = VoidageModel::kSlab;
  double voidage_floor = 0.3;           ///< ε clamp for the solver only
  double initial_temperature = 368.15;  ///< [K] gas in the bed at gas-on
  InletJetParams jet;
};

enum class NusseltModel { kRanzMarshall, kGunn };

/// Gas and particle energy equations (PHYSICS.md §4).
struct EnergyParams {
  bool enabled = true;
  NusseltModel nusselt = NusseltModel::kRanzMarshall;
  bool contact_conduction = false;
};

enum class BridgeRadius { kReduced, kParticle };
enum class BridgeJudgement { kAtSeparation, kContinuous };

/// Viscous-flow solid bridges (PHYSICS.md §5).
struct BridgeParams {
  bool enabled = true;
  BridgeRadius radius = BridgeRadius::kReduced;
  BridgeJudgement judgement = BridgeJudgement::kAtSeparation;
  double neck_cap = 0.3;     ///< x ≤ neck_cap · r_min
  double start_delay = 0.0;  ///< [s] after settling before bridges grow
};

/// Agglomerates made at the start by gluing chosen particles into rigid bodies.
struct AgglomerateParams {
  std::vector<std::vector<int>> glue_groups;  ///< particle indices per body, each ≥ 2
  /// Translation only: bodies keep their orientation, L = 0 (the model the paper argues against).
  bool frozen_rotation = false;
};

/// Time stepping (PHYSICS.md §1–§2).
struct NumericsParams {
  double dem_time_step = 5e-7;  ///< [s]
  double cfd_time_step = 1e-4;  ///< [s]; a whole number of DEM steps
  double duration = 1.0;        ///< simulated time after settling [s]
  double neighbor_skin = 1e-4;  ///< Verlet skin [m]
};

/// Settling under gravity before the hot gas is switched on (gas, heat, cohesion off).
struct SettlingParams {
  bool enabled = true;
  double duration = 1.0;  ///< [s]
};

/// What is written and how often.
struct OutputParams {
  double stats_interval = 0.01;      ///< [s] between stats frames
  double snapshot_interval = 0.1;    ///< [s] between particle snapshots; 0: none
  double checkpoint_interval = 0.1;  ///< [s] between checkpoints; 0: only at the end
  int agglomerate_size_bins = 20;    ///< size histogram: 1 … N−1 and ≥ N
  int log_bins = 40;                 ///< bins of the log-spaced distributions
  /// [s] between ΔP samples (/pressure_signal/, a plant's transducer), rounded to whole CFD
  /// steps; 0: none.
  double pressure_sample_interval = 0.005;
};

/// Where the initial state comes from: a fresh insertion, or an earlier run's checkpoint.
struct StartStateParams {
  std::string checkpoint_path;  ///< absolute; empty: not from a file
  std::string job_id;           ///< an earlier job on the server; empty: not from a job
  bool gas = false;             ///< also take the gas field
  bool enabled() const { return !checkpoint_path.empty() || !job_id.empty(); }
};

/// Everything one case needs.
struct CaseParams {
  std::string name = "case";
  std::uint64_t seed = 1;
  std::vector<MaterialParams> materials{MaterialParams{}};
  InsertionParams insertion;
  GeometryParams geometry;
  ContactParams contact;
  GravityParams gravity;
  GasParams gas;
  EnergyParams energy;
  BridgeParams bridges;
  AgglomerateParams agglomerates;
  NumericsParams numerics;
  SettlingParams settling;
  OutputParams output;
  StartStateParams start_state;
};

}  // namespace hotbed::params
