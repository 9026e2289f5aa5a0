#pragma once
/// \file degree_dispatch.hpp
/// \brief Select the compile-time degree instantiation from a runtime degree, once, on the host.

#include <stdexcept>
#include <string>
#include <type_traits>

namespace slipscale::basis {

/// \brief Calls f(std::integral_constant<int, P>{}) for P = degree in 1..4.
template <class F>
decltype(auto) with_degree(int degree, F&& f) {
  switch (degree) {
    case 1:
      return f(std::integral_constant<int, 1>{});
    case 2:
      return f(std::integral_constant<int, 2>{});
    case 3:
      return f(std::integral_constant<int, 3>{});
    case 4:
      return f(std::integral_constant<int, 4>{});
    default:
      throw std::invalid_argument("with_degree: degree " + std::to_string(degree) +
                                  " not in {1,2,3,4}");
  }
}

}  // namespace slipscale::basis
