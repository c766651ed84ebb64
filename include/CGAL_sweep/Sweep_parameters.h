// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_SWEEP_PARAMETERS_H
#define CGAL_SWEEP_SWEEP_PARAMETERS_H

/// \file Sweep_parameters.h
/// Named parameters of CGAL_sweep. In CGAL 5.5 a package's own parameters must start a chain:
/// `CGAL::Sweep::parameters::angle_tolerance(30).vertex_point_map(vpm)`.

#include <CGAL/Named_function_parameters.h>

#include <thread>

namespace CGAL {
namespace Sweep {
namespace internal_np {
enum angle_tolerance_t { angle_tolerance };
enum number_of_threads_t { number_of_threads };
enum use_sweep_verification_t { use_sweep_verification };
} // namespace internal_np

namespace parameters {

/// Half-width, in degrees, of the fuzzy range around 90, 180, 270 and 360 degrees inside which an
/// angle gets the type End, Side, Corner or Reversal (White & Tautges 2000, §2 and Theorem 2:
/// "approximately 45 degrees on either side"). Default: 45. With a smaller value, angles outside
/// every range leave their vertex or curve unclassified, and the surface is paved.
inline CGAL::Named_function_parameters<double, internal_np::angle_tolerance_t>
angle_tolerance(double degrees)
{
  return CGAL::Named_function_parameters<double, internal_np::angle_tolerance_t>(degrees);
}

/// Same, appended to other named parameters: `angle_tolerance(30, number_of_threads(1))`.
template <class T, class Tag, class Base>
CGAL::Named_function_parameters<double, internal_np::angle_tolerance_t, CGAL::Named_function_parameters<T, Tag, Base>>
angle_tolerance(double degrees, const CGAL::Named_function_parameters<T, Tag, Base>& np)
{
  return CGAL::Named_function_parameters<double, internal_np::angle_tolerance_t,
                                         CGAL::Named_function_parameters<T, Tag, Base>>(degrees, np);
}

/// Number of threads for the per-volume stages of assemblies (default: the number of hardware
/// threads; 1 runs serially). Results do not depend on it.
inline CGAL::Named_function_parameters<unsigned, internal_np::number_of_threads_t>
number_of_threads(unsigned n)
{
  return CGAL::Named_function_parameters<unsigned, internal_np::number_of_threads_t>(n);
}

/// Same, appended to other named parameters: `number_of_threads(2, angle_tolerance(30))`.
template <class T, class Tag, class Base>
CGAL::Named_function_parameters<unsigned, internal_np::number_of_threads_t, CGAL::Named_function_parameters<T, Tag, Base>>
number_of_threads(unsigned n, const CGAL::Named_function_parameters<T, Tag, Base>& np)
{
  return CGAL::Named_function_parameters<unsigned, internal_np::number_of_threads_t,
                                         CGAL::Named_function_parameters<T, Tag, Base>>(n, np);
}

/// Whether detect_assembly() falls back on sweep verification for the volumes that local
/// detection rejects (Shepherd et al. 2000, §6; see detect_sweep_with_verification.h).
/// Default: true.
inline CGAL::Named_function_parameters<bool, internal_np::use_sweep_verification_t> use_sweep_verification(bool b)
{
  return CGAL::Named_function_parameters<bool, internal_np::use_sweep_verification_t>(b);
}

/// Same, appended to other named parameters: `use_sweep_verification(false, angle_tolerance(30))`.
template <class T, class Tag, class Base>
CGAL::Named_function_parameters<bool, internal_np::use_sweep_verification_t, CGAL::Named_function_parameters<T, Tag, Base>>
use_sweep_verification(bool b, const CGAL::Named_function_parameters<T, Tag, Base>& np)
{
  return CGAL::Named_function_parameters<bool, internal_np::use_sweep_verification_t,
                                         CGAL::Named_function_parameters<T, Tag, Base>>(b, np);
}

using CGAL::parameters::default_values;

} // namespace parameters

/// Default of parameters::angle_tolerance().
const double default_angle_tolerance = 45.0;

template <class NP>
double get_angle_tolerance(const NP& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  return choose_parameter(get_parameter(np, internal_np::angle_tolerance), default_angle_tolerance);
}

template <class NP>
unsigned get_number_of_threads(const NP& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  unsigned hw = std::thread::hardware_concurrency();
  return choose_parameter(get_parameter(np, internal_np::number_of_threads), hw == 0 ? 1u : hw);
}

} // namespace Sweep
} // namespace CGAL

#endif
