#pragma once
/// \file flat_state.hpp
/// \brief A state flattened to doubles for a checkpoint, and read back in the same order with
/// its length checked (a short or long section is a damaged or mismatched checkpoint).

#include <stdexcept>
#include <string>
#include <vector>

namespace slipscale::util {

class FlatWriter {
 public:
  void put(double x) { v_.push_back(x); }
  void put(const std::vector<double>& x) {
    put(static_cast<double>(x.size()));
    v_.insert(v_.end(), x.begin(), x.end());
  }
  std::vector<double>& values() { return v_; }

 private:
  std::vector<double> v_;
};

class FlatReader {
 public:
  FlatReader(const std::vector<double>& v, std::string what) : v_(v), what_(std::move(what)) {}
  double get() {
    if (i_ >= v_.size()) fail();
    return v_[i_++];
  }
  int get_int() { return static_cast<int>(get()); }
  std::vector<double> get_vector() {
    const size_t n = static_cast<size_t>(get());
    if (i_ + n > v_.size()) fail();
    std::vector<double> x(v_.begin() + static_cast<long>(i_),
                          v_.begin() + static_cast<long>(i_ + n));
    i_ += n;
    return x;
  }
  /// \brief Whether every value was read (a section that an older version wrote may end early).
  bool at_end() const { return i_ == v_.size(); }
  /// \brief Every value was read (else the section does not match this run).
  void done() const {
    if (i_ != v_.size()) fail();
  }

 private:
  [[noreturn]] void fail() const {
    throw std::runtime_error("checkpoint section '" + what_ + "' does not match this run (" +
                             std::to_string(v_.size()) + " values)");
  }
  const std::vector<double>& v_;
  std::string what_;
  size_t i_ = 0;
};

}  // namespace slipscale::util
