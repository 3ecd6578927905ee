// Element averages of the homogeneous equilibrium model, eqs. (36)-(38):
// <q> = sum_k f^k q^k, weighted by the volume fractions f^k (eq. 23).
//
// Void (no stiffness, no mass) enters with zero pressure, extra stress and
// density, so each average is the average over the present materials scaled
// by the non-void fraction; an all-void element averages to exactly zero.
#pragma once

#include <span>

#include "rules/stress_vector.hpp"

namespace mixture {

/// <p> of eq. (37) [Pa], pressure positive in compression (eq. 3).
double mixture_pressure(std::span<const double> fractions, std::span<const double> pressures);

/// <rho> of eq. (38) [kg/m^3]; densities must be >= 0.
double mixture_density(std::span<const double> fractions, std::span<const double> densities);

/// <s> of eq. (36) [Pa]: stresses holds 4 components per material.
StressVector mixture_extra_stress(std::span<const double> fractions, std::span<const double> stresses);

/// p^G = p^G' + p^fG, the granular term of (37).
double granular_pressure(double effective_pressure, double pore_pressure);

/// rho^G = (1 - n^G) rho^sG + n^G rho^fG, the granular term of (38).
double granular_density(double porosity, double grain_density, double fluid_density);

/// s^G = s^G' + n^G s^fG, the granular term of (36).
StressVector granular_extra_stress(const StressVector& effective_extra_stress, double porosity,
                                   const StressVector& pore_fluid_extra_stress);

}  // namespace mixture
