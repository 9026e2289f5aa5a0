#pragma once
/// \file vector_values.hpp
/// \brief This rank's values of a vector as plain doubles and back (checkpoints).

#include <stdexcept>
#include <string>
#include <vector>

#include "assembly/tpetra_types.hpp"

namespace slipscale::assembly {

inline std::vector<double> local_values(const Vector& v) {
  auto h = v.getLocalViewHost(Tpetra::Access::ReadOnly);
  return std::vector<double>(h.data(), h.data() + h.extent(0));
}

/// \brief Throws std::runtime_error naming `what` when the sizes differ.
inline void set_local_values(Vector& v, const std::vector<double>& x, const std::string& what) {
  auto h = v.getLocalViewHost(Tpetra::Access::OverwriteAll);
  if (x.size() != h.extent(0))
    throw std::runtime_error("checkpoint: '" + what + "' holds " + std::to_string(x.size()) +
                             " values on this rank, the run " + std::to_string(h.extent(0)));
  for (size_t i = 0; i < x.size(); ++i) h(i, 0) = x[i];
}

}  // namespace slipscale::assembly
