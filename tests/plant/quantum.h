#pragma once
// The step the plant tests advance by: the cosim's default quantum.
inline constexpr double kQuantum_s = 10e-6;
