// Argument checks shared by the mixture rules. Each throws mixture::Error
// with a message naming the argument (and the material index for arrays).
#pragma once

#include <span>

namespace mixture {

/// Sum of the volume fractions must be 1 within this absolute tolerance, eq. (22).
inline constexpr double fraction_sum_tolerance = 1e-12;

/// NOT_FINITE unless x is finite.
void require_finite(double x, const char* name);
/// NOT_FINITE naming the first entry of values that is NaN or infinite.
void require_finite(std::span<const double> values, const char* name);
/// Volume fractions f^k of eq. (21): at least one, finite, each in [0, 1],
/// summing to 1 within fraction_sum_tolerance (eq. 22); INVALID_ARGUMENT otherwise.
void require_fractions(std::span<const double> fractions, const char* name);
/// INVALID_ARGUMENT unless two per-material arrays have the same length.
void require_same_count(std::size_t expected, std::size_t actual, const char* name);
/// Bulk moduli K^k per material: finite and >= 0, where 0 marks void;
/// INVALID_PARAMETER if negative.
void require_moduli_or_void(std::span<const double> moduli, const char* name);
/// A material parameter that must be finite and > 0 (INVALID_PARAMETER).
void require_positive_parameter(double x, const char* name);
/// A material parameter that must be finite and >= 0 (INVALID_PARAMETER).
void require_non_negative_parameter(double x, const char* name);
/// Porosity n^G of eq. (31) for a granular material: finite, in (0, 1)
/// (INVALID_ARGUMENT).
void require_porosity(double n, const char* name);

}  // namespace mixture
