// Pi and the degree/radian factors, in one place: every angle bound is
// given in degrees and every trigonometric call takes radians.
//
// kRadiansPerDegree is the rounded pi / 180 and kDegreesPerRadian the
// rounded 180 / pi. Where a computation was written as `x * kPi / 180` or
// `x * 180 / kPi` it stays so: that rounds differently from multiplying by
// the factor, and outputs are kept bit for bit.
#pragma once

namespace ninety {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadiansPerDegree = kPi / 180.0;
constexpr double kDegreesPerRadian = 180.0 / kPi;

}  // namespace ninety
