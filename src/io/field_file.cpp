#include "io/field_file.hpp"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "io/h5_file.hpp"
#include "io/output_dir.hpp"

namespace slipscale::io {

namespace {

const char* units_text =
    "lengths um; time us; stress MPa; dissipation density MPa/us (power per reference volume); "
    "temperature K; contact pressure and traction MPa (force per slave length, unit depth); "
    "slip rate m/s (= um/us); conductance uW/(um^2 K); Xi_e, Xi_v sqrt(MPa)";

/// The frame file of an accepted step, relative to the output directory.
std::string frame_file(long long step) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "fields/%09lld.h5", step);
  return buf;
}

/// The accepted step of a frame file's name (-1: not a frame file).
long long frame_step(const std::string& name) {
  if (name.size() != 12 || name.substr(9) != ".h5") return -1;
  for (int i = 0; i < 9; ++i)
    if (!std::isdigit(static_cast<unsigned char>(name[i]))) return -1;
  return std::stoll(name.substr(0, 9));
}

}  // namespace

FieldFile::FieldFile(const std::string& dir, MPI_Comm comm, const std::string& scene_yaml,
                     const std::string& code_version, bool append, long long keep_steps)
    : dir_(dir), comm_(comm), scene_(scene_yaml), version_(code_version) {
  namespace fs = std::filesystem;
  MPI_Comm_rank(comm, &rank_);
  if (rank_ == 0) {
    // Rank 0 alone keeps the frame list (it writes the XDMF).
    fs::create_directories(dir + "/fields");
    std::map<long long, std::string> kept;
    for (const auto& e : fs::directory_iterator(dir + "/fields")) {
      const std::string name = e.path().filename();
      const long long step = frame_step(name);
      if (append && step >= 0 && step <= keep_steps)
        kept[step] = "fields/" + name;
      else if (step >= 0 || (name.size() > 4 && name.substr(name.size() - 4) == ".tmp"))
        fs::remove(e.path());  // a new run's, or after the checkpoint, or unfinished
    }
    for (const auto& [step, file] : kept) {
      H5File f(dir + "/" + file, H5File::Mode::read, MPI_COMM_SELF);
      frames_.push_back({file, f.real_attribute("/", "time_us")});
    }
  }
  MPI_Barrier(comm);
}

FieldFile::~FieldFile() = default;

void FieldFile::write_frame(long long step, double time_us, double t_over_T0,
                            const std::vector<FieldGrid>& grids) {
  const std::string file = frame_file(step), path = dir_ + "/" + file, tmp = path + ".tmp";
  {
    H5File f(tmp, H5File::Mode::create, comm_);
    f.set_attribute("/", "scene", scene_);
    f.set_attribute("/", "code_version", version_);
    f.set_attribute("/", "units", std::string(units_text));
    f.set_attribute("/", "step", step);
    f.set_attribute("/", "time_us", time_us);
    f.set_attribute("/", "t_over_T0", t_over_T0);
    layout_.clear();
    for (const FieldGrid& grid : grids) {
      f.create_group("/" + grid.name);
      const long long n = grid.ny > 0 ? grid.nx * grid.ny : grid.nx;
      FieldGrid layout{grid.name, grid.nx, grid.ny, grid.own_xdmf, {}, {}};
      for (const FieldArray& a : grid.arrays) {
        f.write_rows("/" + grid.name + "/" + a.name, n, a.components, grid.my_points, a.values);
        layout.arrays.push_back({a.name, a.components, {}});
      }
      layout_.push_back(layout);
    }
    f.close();
  }
  int ok = rank_ != 0 || std::rename(tmp.c_str(), path.c_str()) == 0;
  MPI_Bcast(&ok, 1, MPI_INT, 0, comm_);
  if (!ok) throw H5Error("cannot rename '" + tmp + "' to '" + path + "'");
  frames_.push_back({file, time_us});
  write_xdmf();
}

/// The XDMF of the grids in fields.xdmf (own false) or of the grid `name` (own true).
std::string FieldFile::xdmf_text(bool own, const std::string& name) const {
  std::ostringstream x;
  x.precision(12);
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"2.0\">\n<Domain>\n"
    << "<Grid Name=\"slipscale\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const Frame& f : frames_) {
    x << "<Grid Name=\"frame\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
      << "<Time Value=\"" << f.time << "\"/>\n";
    for (const FieldGrid& grid : layout_) {
      if (grid.ny == 0 || grid.own_xdmf != own || (own && grid.name != name)) continue;
      const std::string dims = "1 " + std::to_string(grid.ny) + " " + std::to_string(grid.nx);
      auto item = [&](const FieldArray& a) {
        std::ostringstream d;
        d << "<DataItem Dimensions=\"" << grid.nx * grid.ny
          << (a.components > 1 ? " " + std::to_string(a.components) : "")
          << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << f.file << ":/"
          << grid.name << "/" << a.name << "</DataItem>\n";
        return d.str();
      };
      x << "<Grid Name=\"" << grid.name << "\" GridType=\"Uniform\">\n"
        << "<Topology TopologyType=\"3DSMesh\" Dimensions=\"" << dims << "\"/>\n";
      for (const FieldArray& a : grid.arrays)
        if (a.name == "x") x << "<Geometry GeometryType=\"XYZ\">\n" << item(a) << "</Geometry>\n";
      for (const FieldArray& a : grid.arrays) {
        if (a.name == "x") continue;
        x << "<Attribute Name=\"" << a.name << "\" AttributeType=\""
          << (a.components == 3 ? "Vector" : "Scalar") << "\" Center=\"Node\">\n"
          << item(a) << "</Attribute>\n";
      }
      x << "</Grid>\n";
    }
    x << "</Grid>\n";
  }
  x << "</Grid>\n</Domain>\n</Xdmf>\n";
  return x.str();
}

void FieldFile::write_xdmf() const {
  if (rank_ != 0) return;
  write_atomically(dir_ + "/fields.xdmf", xdmf_text(false, ""));
  for (const FieldGrid& grid : layout_)
    if (grid.own_xdmf && grid.ny > 0)
      write_atomically(dir_ + "/fields-" + grid.name + ".xdmf", xdmf_text(true, grid.name));
}

}  // namespace slipscale::io
