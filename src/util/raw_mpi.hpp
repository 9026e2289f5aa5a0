#pragma once
/// \file raw_mpi.hpp
/// \brief The MPI communicator under a Teuchos communicator (for HDF5 and MPI windows).

#include <mpi.h>

#include <Teuchos_DefaultMpiComm.hpp>

namespace slipscale::util {

inline MPI_Comm raw_mpi(const Teuchos::Comm<int>& comm) {
  const auto& mpi = dynamic_cast<const Teuchos::MpiComm<int>&>(comm);
  return (*mpi.getRawMpiComm())();
}

}  // namespace slipscale::util
