#include "io/run_files.hpp"

#include <Teuchos_TimeMonitor.hpp>

#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "util/profile.hpp"

namespace slipscale::io {

void write_timings(const Teuchos::Comm<int>& comm, const std::string& dir) {
  std::ostringstream timings;
  Teuchos::TimeMonitor::summarize(Teuchos::ptrFromRef(comm), timings, false, true, false);
  if (comm.getRank() == 0) std::ofstream(dir + "/timings.txt") << timings.str();
}

void write_profile(const Teuchos::Comm<int>& comm, const std::string& dir, bool print) {
  std::ostringstream tree;
  util::report_profile(Teuchos::rcpFromRef(comm), tree);
  if (comm.getRank() != 0) return;
  std::ofstream(dir + "/profile.txt") << tree.str();
  if (print) std::cout << "\nprofile (" << dir << "/profile.txt):\n" << tree.str();
}

void plot(const std::string& script, const std::string& dir, const std::string& png) {
#ifdef SLIPSCALE_PYTHON
  const std::string cmd = std::string(SLIPSCALE_PYTHON) + " " + SLIPSCALE_PLOT_DIR + "/" + script +
                          " " + dir + " > /dev/null 2>&1";
  if (std::system(cmd.c_str()) == 0)
    std::cout << "plot: " << dir << "/" << png << "\n";
  else
    std::cout << "plot: skipped (" << SLIPSCALE_PYTHON << " could not run the plot script)\n";
#else
  (void)script, (void)dir, (void)png;
  std::cout << "plot: skipped (no Python with matplotlib was found when slipscale was built)\n";
#endif
}

CompressionWriter::CompressionWriter(const std::string& path, double ramp_time, int ramp_steps,
                                     double length)
    : csv_(path), ramp_time_(ramp_time), L_(length), steps_(ramp_steps) {
  csv_ << "step,t,pressure,newton_its,linear_its,cutbacks,slave_mean_uy,master_mean_uy,"
          "master_uy_homogeneous,V1,V2,He1,Hv1,He2,Hv2\n";
  csv_.precision(12);
  std::cout << "step  pressure    newton  linear  slave <u_y>top   master <u_y>top\n";
}

void CompressionWriter::step(const problems::CompressionStep& st) {
  ++step_;
  const auto& I = st.integrals;
  csv_ << step_ << "," << step_ * ramp_time_ / steps_ << "," << st.pressure << ","
       << st.newton_iterations << "," << st.linear_iterations << "," << st.cutbacks << ","
       << st.slave_mean_uy << "," << st.master_mean_uy << "," << st.master_uy_homogeneous << ","
       << I[0].viscous / L_ << "," << I[1].viscous / L_ << "," << I[0].heating_e / L_ << ","
       << I[0].heating_v / L_ << "," << I[1].heating_e / L_ << "," << I[1].heating_v / L_
       << std::endl;
  std::cout << std::setw(4) << step_ << std::setw(10) << st.pressure << std::setw(9)
            << st.newton_iterations << std::setw(8) << st.linear_iterations << std::setw(17)
            << std::setprecision(8) << st.slave_mean_uy << std::setw(18) << st.master_mean_uy
            << std::setprecision(6)
            << (st.cutbacks ? "  (" + std::to_string(st.cutbacks) + " cutbacks)" : "") << "\n";
}

}  // namespace slipscale::io
