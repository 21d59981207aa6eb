#pragma once
// Physical and numerical constants (SI).

namespace hotbed {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kGasConstant = 8.314462618;  ///< R [J/(mol K)]
inline constexpr double kZeroCelsius = 273.15;       ///< [K]
inline constexpr double kStandardGravity = 9.81;     ///< [m/s²], the value the study uses
inline constexpr double kAtmosphere = 101325.0;      ///< [Pa]

}  // namespace hotbed
