#pragma once
// Physical constants in SI units.
namespace mlf {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kGravity = 9.81;  // m/s^2, standard value used throughout Deen et al.'s (2006) cases

}  // namespace mlf
