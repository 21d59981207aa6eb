#pragma once
// Writer of a run's results: DIR/results.h5 laid out as DESIGN.md §4 fixes it, plus
// DIR/results.xmf, the XDMF index ParaView opens the particle snapshots through.
//
//   /                      attrs hotbed_version, case_json, seed, threads, status ("RUNNING"
//                          until finish()), wall_seconds, particle_steps
//   /timeseries/NAME       1-D, one value per stats frame (float64, or int64 for counts)
//   /distributions/NAME/   bin_edges (bins + 1), counts (frames × bins, int64)
//   /profiles/             z (cell centres), NAME (frames × nz, float64)
//   /snapshots/NNNNNN/     attr time; position, velocity (n×3 float64), radius, temperature
//                          (float64), body (int32, −1 for a free sphere), id (int32, the
//                          sphere's index in the case; the spheres are listed in id order)
//   /pressure_signal/      with gas: time [s] and pressure_drop [Pa] (float64, 1-D), ΔP sampled
//                          every output.pressure_sample_interval_s as a plant's transducer would
//   /elutriation/          once a sphere has left through the open top: one entry per sphere
//                          that left, in the order they left: id (int32), time [s], mass [kg],
//                          temperature [K] (float64)
//   /snapshots/NNNNNN/gas/ with gas: attrs nx, nz, width, thickness, height; cell fields
//                          (nx·nz, x fastest) voidage, pressure [Pa], gas_temperature [K],
//                          gas_velocity (nx·nz × 3, interstitial, at the cell centres) [m/s]
//
// The file is flushed after every frame, so it stays readable up to the last whole frame if
// the process dies. Not safe to use from two threads at once.

#include <concepts>
#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "hotbed/core/error.h"
#include "hotbed/core/vec3.h"
#include "hotbed/gas/gas_field.h"
#include "hotbed/io/hdf5_file.h"
#include "hotbed/io/xdmf.h"
#include "hotbed/particles/elutriated_sphere.h"
#include "hotbed/particles/particle_store.h"

namespace hotbed::io {

/// Root attributes written when a run starts.
struct RunInfo {
  std::string hotbed_version;  ///< empty: this build's version
  std::string case_json;       ///< the full case as JSON
  std::uint64_t seed = 0;      ///< the case's random seed (stored as uint64)
  std::int64_t threads = 1;    ///< worker threads of the run
  /// Where the initial state came from (source, its time and step, the checkpoint's SHA-256);
  /// empty for a fresh start, and then no start_state attribute is written.
  std::string start_state;
};

/// Root attributes written when a run ends.
struct RunSummary {
  double wall_seconds = 0.0;        ///< wall-clock duration [s]
  std::int64_t particle_steps = 0;  ///< particles × DEM steps done
  std::string status;               ///< final job state as spelled in the proto, e.g. SUCCEEDED
  /// More root attributes (name, value), e.g. the energy accounting of a case with heat.
  std::vector<std::pair<std::string, double>> attributes = {};
};

/// One column of a stats frame: its dataset name under /timeseries/ and its value. A float
/// value is stored as float64, an integer value (a count) as int64.
struct TimeseriesColumn {
  std::string name;
  std::variant<double, std::int64_t> value;
};

/// One stats frame: an ordered list of columns.
struct TimeseriesRow {
  std::vector<TimeseriesColumn> columns;

  /// Adds a float64 column; returns *this for chaining.
  TimeseriesRow& add(std::string name, double value) {
    columns.push_back({std::move(name), value});
    return *this;
  }
  /// Adds an int64 column (a count such as `contacts`); returns *this for chaining.
  template <std::integral I>
  TimeseriesRow& add(std::string name, I value) {
    columns.push_back({std::move(name), static_cast<std::int64_t>(value)});
    return *this;
  }
};

/// The particle fields of one snapshot; every span has the same length n.
struct SnapshotData {
  std::span<const Vec3> position;         ///< [m]
  std::span<const Vec3> velocity;         ///< [m/s]
  std::span<const double> radius;         ///< [m]
  std::span<const double> temperature;    ///< [K]
  std::span<const std::int32_t> body;     ///< −1: free sphere, else body index
  const gas::GasField* gas = nullptr;     ///< the gas fields too, when given
  std::span<const std::int32_t> id = {};  ///< sphere ids; written when given
};

/// Writes DIR/results.h5 and DIR/results.xmf for one run.
class ResultsWriter {
 public:
  static constexpr const char* kResultsName = "results.h5";
  static constexpr const char* kXdmfName = "results.xmf";

  /// Creates `dir` if needed and DIR/results.h5 (replacing an old one and removing a stale
  /// results.xmf), with the root attributes of `info` and status "RUNNING".
  static Result<ResultsWriter> create(const std::filesystem::path& dir, const RunInfo& info);

  /// Reopens DIR/results.h5 of an interrupted run to go on from a checkpoint taken after
  /// `frames` stats frames and `snapshots` snapshots (indices 0 … snapshots − 1). Rows past
  /// `frames` (timeseries, distribution counts, profiles) and later snapshots, written after
  /// that checkpoint, are dropped; status goes back to "RUNNING"; results.xmf is rewritten.
  static Result<ResultsWriter> resume(const std::filesystem::path& dir, std::int64_t frames,
                                      std::int64_t snapshots, std::int64_t pressure_samples = 0);

  /// Appends one stats frame to /timeseries/. The first row fixes the column names and
  /// types; every later row must have exactly those (in any order), else an Error names the
  /// column at fault and nothing is written.
  Status append_timeseries(const TimeseriesRow& row);

  /// Appends one frame of histogram `name` to /distributions/NAME/: `counts` becomes a row of
  /// counts (frames × bins). `bin_edges` (bins + 1 values) is written on the first frame and
  /// must be the same on later ones.
  Status append_distribution(std::string_view name, std::span<const double> bin_edges,
                             std::span<const std::int64_t> counts);

  /// Appends ΔP samples to /pressure_signal/: `time` [s] and `pressure_drop` [Pa], one value
  /// of each per sample.
  Status append_pressure_samples(std::span<const double> time,
                                 std::span<const double> pressure_drop);

  /// Appends one frame of vertical profile `name` (e.g. voidage) to /profiles/NAME
  /// (frames × nz). `z` [m], the cell centres, is written once as /profiles/z and must be the
  /// same for every profile and frame.
  Status append_profile(std::string_view name, std::span<const double> z,
                        std::span<const double> values);

  /// Writes /snapshots/NNNNNN/ (index 0 … 999999) at simulated time `time_s` [s] from
  /// `particles`, then rewrites results.xmf. Writing an index again replaces that snapshot.
  Status write_snapshot(int index, double time_s, const particles::ParticleStore& particles);
  /// As above, from spans (all of one length).
  Status write_snapshot(int index, double time_s, const SnapshotData& data);

  /// Writes /elutriation/ from every sphere that has left so far, replacing what was there.
  Status write_elutriated(std::span<const particles::ElutriatedSphere> spheres);

  /// Writes the closing root attributes, flushes and closes the file. Later calls fail.
  Status finish(const RunSummary& summary);

  /// The directory given to create().
  const std::filesystem::path& directory() const { return dir_; }
  /// DIR/results.h5.
  std::filesystem::path results_path() const { return dir_ / kResultsName; }
  /// DIR/results.xmf.
  std::filesystem::path xdmf_path() const { return dir_ / kXdmfName; }

 private:
  ResultsWriter(std::filesystem::path dir, Hdf5File file);

  Error error(std::string_view path, std::string_view message) const;
  Status check_open() const;
  Status check_timeseries_row(const TimeseriesRow& row) const;
  Status reload(std::int64_t frames, std::int64_t snapshots, std::int64_t pressure_samples);
  Status write_xdmf() const;
  Result<XdmfGasGrid> write_gas_fields(const std::string& group, const gas::GasField& gas);

  struct ColumnSpec {
    std::string name;
    std::size_t type;  // index into TimeseriesColumn::value
  };

  std::filesystem::path dir_;
  Hdf5File file_;
  std::vector<ColumnSpec> columns_;
  std::uint64_t timeseries_rows_ = 0;
  std::map<std::string, std::vector<double>, std::less<>> bin_edges_;
  std::vector<double> profile_z_;
  std::map<int, XdmfSnapshot> snapshots_;
};

}  // namespace hotbed::io
