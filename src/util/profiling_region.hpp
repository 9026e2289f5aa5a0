#pragma once
/// \file profiling_region.hpp
/// \brief A Kokkos profiling region for the lifetime of a scope (Kokkos 3.4 has no ScopedRegion).

#include <Kokkos_Core.hpp>
#include <string>

namespace slipscale::util {

class ProfilingRegion {
 public:
  explicit ProfilingRegion(const std::string& name) { Kokkos::Profiling::pushRegion(name); }
  ~ProfilingRegion() { Kokkos::Profiling::popRegion(); }
  ProfilingRegion(const ProfilingRegion&) = delete;
  ProfilingRegion& operator=(const ProfilingRegion&) = delete;
};

}  // namespace slipscale::util
