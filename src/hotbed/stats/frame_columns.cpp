#include "hotbed/stats/frame_columns.h"

#include <cmath>
#include <limits>
#include <vector>

namespace hotbed::stats {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A column of a plain member of FrameStats.
template <typename T>
FrameColumn member(std::string_view name, std::string_view field, T FrameStats::*m) {
  constexpr bool integer = std::is_integral_v<T>;
  return {name, field, integer,
          [m](const FrameStats& f) -> std::optional<ColumnValue> {
            if constexpr (integer)
              return ColumnValue(static_cast<std::int64_t>(f.*m));
            else
              return ColumnValue(static_cast<double>(f.*m));
          },
          [m](FrameStats& f, ColumnValue v) {
            if constexpr (integer)
              f.*m = static_cast<T>(std::get<std::int64_t>(v));
            else
              f.*m = as_double(v);
          }};
}

// A column of the bed statistics (cases with gas); ΔP is NaN while the gas is off.
FrameColumn bed(std::string_view name, std::string_view field, double BedStats::*m) {
  return {name, field, false,
          [m](const FrameStats& f) -> std::optional<ColumnValue> {
            if (!f.bed) return std::nullopt;
            return ColumnValue((*f.bed).*m);
          },
          [m](FrameStats& f, ColumnValue v) {
            if (!f.bed) f.bed = BedStats{kNaN, kNaN, 0.0, 0.0, {}};
            (*f.bed).*m = as_double(v);
          }};
}

// A column of the defluidization forecast: NaN in a case with gas while none is made.
FrameColumn forecast_column(std::string_view name, std::string_view field, double Forecast::*m) {
  return {name, field, false,
          [m](const FrameStats& f) -> std::optional<ColumnValue> {
            if (!f.bed) return std::nullopt;
            return ColumnValue(f.forecast ? (*f.forecast).*m : kNaN);
          },
          [m](FrameStats& f, ColumnValue v) {
            if (!std::isfinite(as_double(v))) return;
            if (!f.forecast) f.forecast = Forecast{kNaN, kNaN, kNaN};
            (*f.forecast).*m = as_double(v);
          }};
}

std::vector<FrameColumn> make_columns() {
  return {
      member("time", "time_s", &FrameStats::time),
      member("step", "step", &FrameStats::step),
      member("phase", "", &FrameStats::phase),  // streamed as the RunPhase enum
      member("contacts", "contacts", &FrameStats::contacts),
      member("wall_contacts", "wall_contacts", &FrameStats::wall_contacts),
      member("kinetic_energy", "kinetic_energy_j", &FrameStats::kinetic_energy),
      member("agglomerate_count", "agglomerate_count", &FrameStats::agglomerate_count),
      member("particles_in_agglomerates", "particles_in_agglomerates",
             &FrameStats::particles_in_agglomerates),
      member("largest_agglomerate", "largest_agglomerate", &FrameStats::largest_agglomerate),
      member("mean_particle_temperature", "mean_particle_temperature_k",
             &FrameStats::mean_particle_temperature),
      member("max_particle_temperature", "max_particle_temperature_k",
             &FrameStats::max_particle_temperature),
      member("merge_energy_loss", "merge_energy_loss_j", &FrameStats::merge_energy_loss),
      member("elutriated_spheres", "elutriated_spheres", &FrameStats::elutriated_spheres),
      member("elutriated_mass", "elutriated_mass_kg", &FrameStats::elutriated_mass),
      {"bridges", "bridges", true,
       [](const FrameStats& f) -> std::optional<ColumnValue> {
         if (!f.bridges) return std::nullopt;
         return ColumnValue(*f.bridges);
       },
       [](FrameStats& f, ColumnValue v) { f.bridges = std::get<std::int64_t>(v); }},
      {"sintered_pairs", "sintered_pairs", true,
       [](const FrameStats& f) -> std::optional<ColumnValue> {
         if (!f.bridges) return std::nullopt;  // with bridges only
         return ColumnValue(f.sintered_pairs);
       },
       [](FrameStats& f, ColumnValue v) { f.sintered_pairs = std::get<std::int64_t>(v); }},
      {"gas_outlet_temperature", "gas_outlet_temperature_k", false,
       [](const FrameStats& f) -> std::optional<ColumnValue> {
         if (!f.gas_outlet_temperature) return std::nullopt;
         return ColumnValue(*f.gas_outlet_temperature);
       },
       [](FrameStats& f, ColumnValue v) { f.gas_outlet_temperature = as_double(v); }},
      {"defluidization_index", "defluidization_index", false,
       [](const FrameStats& f) -> std::optional<ColumnValue> {
         if (!f.bed) return std::nullopt;
         return ColumnValue(f.defluidization ? f.defluidization->index : kNaN);
       },
       [](FrameStats& f, ColumnValue v) {
         if (!f.defluidization) f.defluidization = Defluidization{};
         f.defluidization->index = as_double(v);
       }},
      {"bottom_particle_temperature", "bottom_particle_temperature_k", false,
       [](const FrameStats& f) -> std::optional<ColumnValue> {
         if (!f.bed) return std::nullopt;
         return ColumnValue(f.defluidization && f.defluidization->bottom_temperature > 0.0
                                ? f.defluidization->bottom_temperature
                                : kNaN);
       },
       [](FrameStats& f, ColumnValue v) {
         if (!f.defluidization) f.defluidization = Defluidization{};
         f.defluidization->bottom_temperature = as_double(v);
       }},
      bed("pressure_drop", "pressure_drop_pa", &BedStats::pressure_drop),
      bed("pressure_drop_ratio", "pressure_drop_ratio", &BedStats::pressure_drop_ratio),
      bed("bed_height", "bed_height_m", &BedStats::bed_height),
      bed("bubble_fraction", "bubble_fraction", &BedStats::bubble_fraction),
      {"inlet_superficial_velocity", "inlet_superficial_velocity_m_per_s", false,
       [](const FrameStats& f) -> std::optional<ColumnValue> {
         if (!f.inlet_superficial_velocity) return std::nullopt;
         return ColumnValue(*f.inlet_superficial_velocity);
       },
       [](FrameStats& f, ColumnValue v) { f.inlet_superficial_velocity = as_double(v); }},
      forecast_column("defluidization_forecast", "defluidization_forecast_s", &Forecast::expected),
      forecast_column("defluidization_forecast_low", "defluidization_forecast_low_s",
                      &Forecast::low),
      forecast_column("defluidization_forecast_high", "defluidization_forecast_high_s",
                      &Forecast::high),
  };
}

}  // namespace

std::span<const FrameColumn> frame_columns() {
  static const std::vector<FrameColumn> columns = make_columns();
  return columns;
}

}  // namespace hotbed::stats
