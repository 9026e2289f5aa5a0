#pragma once
/// \file h5_file.hpp
/// \brief A parallel HDF5 file (Debian's libhdf5-openmpi, C API) opened by every rank of a
/// communicator, with the few collective operations the field and checkpoint writers need:
/// groups, replicated attributes, datasets written collectively from rows scattered over the
/// ranks, and per-rank blocks. hdf5.h stays in h5_file.cpp.

#include <mpi.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace slipscale::io {

/// \brief An HDF5 call failed; the message names the file and the operation.
class H5Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class H5File {
 public:
  enum class Mode { create, read };
  /// \brief Collective over comm: create (truncate) or open read-only.
  H5File(const std::string& path, Mode mode, MPI_Comm comm);
  ~H5File();
  H5File(const H5File&) = delete;
  H5File& operator=(const H5File&) = delete;
  /// \brief Close now (collective); the destructor does it otherwise.
  void close();
  /// \brief Flush to the file (collective).
  void flush();
  const std::string& path() const { return path_; }

  void create_group(const std::string& group);

  // Attributes of an object ("/" for the file): the same value given on every rank.
  void set_attribute(const std::string& object, const std::string& name, const std::string& v);
  void set_attribute(const std::string& object, const std::string& name, double v);
  void set_attribute(const std::string& object, const std::string& name, long long v);
  std::string string_attribute(const std::string& object, const std::string& name) const;
  double real_attribute(const std::string& object, const std::string& name) const;
  long long integer_attribute(const std::string& object, const std::string& name) const;

  /// \brief A dataset of `rows` × `cols` doubles (cols = 1: a vector) written collectively:
  /// this rank gives the rows it holds (indices into the dataset, any order, no row given
  /// twice over all ranks) and their values row by row.
  void write_rows(const std::string& name, long long rows, int cols,
                  const std::vector<long long>& my_rows, const std::vector<double>& values);
  /// \brief Every rank gives its own block of doubles; the dataset holds them rank after rank,
  /// and name + "_sizes" the block sizes.
  void write_rank_blocks(const std::string& name, const std::vector<double>& block);
  /// \brief This rank's block of a dataset written by write_rank_blocks with as many ranks.
  std::vector<double> read_rank_block(const std::string& name) const;
  /// \brief A whole dataset (every rank reads it).
  std::vector<double> read_all(const std::string& name) const;

 private:
  std::string path_;
  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
  std::int64_t file_ = -1;
};

}  // namespace slipscale::io
