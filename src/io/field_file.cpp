#include "io/field_file.hpp"

#include <cstdio>
#include <sstream>

#include "io/h5_file.hpp"
#include "io/output_dir.hpp"

namespace slipscale::io {

namespace {

const char* units_text =
    "lengths um; time us; stress MPa; dissipation density MPa/us (power per reference volume); "
    "temperature K; contact pressure and traction MPa (force per slave length, unit depth); "
    "slip rate m/s (= um/us); conductance uW/(um^2 K); Xi_e, Xi_v sqrt(MPa)";

std::string frame_group(long long step) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "/frames/%09lld", step);
  return buf;
}

}  // namespace

FieldFile::FieldFile(const std::string& dir, MPI_Comm comm, const std::string& scene_yaml,
                     const std::string& code_version, bool append, long long keep_steps)
    : dir_(dir), comm_(comm) {
  MPI_Comm_rank(comm, &rank_);
  const std::string path = dir + "/fields.h5";
  file_ =
      std::make_unique<H5File>(path, append ? H5File::Mode::append : H5File::Mode::create, comm);
  if (!append) {
    file_->set_attribute("/", "scene", scene_yaml);
    file_->set_attribute("/", "code_version", code_version);
    file_->set_attribute("/", "units", std::string(units_text));
    file_->create_group("/frames");
    return;
  }
  for (const std::string& name : file_->members("/frames")) {
    const std::string g = "/frames/" + name;
    if (file_->integer_attribute(g, "step") > keep_steps)
      file_->remove(g);
    else
      frames_.push_back({g, file_->real_attribute(g, "time_us")});
  }
}

FieldFile::~FieldFile() = default;

void FieldFile::write_frame(long long step, double time_us, double t_over_T0,
                            const std::vector<FieldGrid>& grids) {
  const std::string g = frame_group(step);
  file_->create_group(g);
  file_->set_attribute(g, "step", step);
  file_->set_attribute(g, "time_us", time_us);
  file_->set_attribute(g, "t_over_T0", t_over_T0);
  layout_.clear();
  for (const FieldGrid& grid : grids) {
    const std::string gg = g + "/" + grid.name;
    file_->create_group(gg);
    const long long n = grid.ny > 0 ? grid.nx * grid.ny : grid.nx;
    FieldGrid layout{grid.name, grid.nx, grid.ny, grid.own_xdmf, {}, {}};
    for (const FieldArray& a : grid.arrays) {
      file_->write_rows(gg + "/" + a.name, n, a.components, grid.my_points, a.values);
      layout.arrays.push_back({a.name, a.components, {}});
    }
    layout_.push_back(layout);
  }
  file_->flush();
  frames_.push_back({g, time_us});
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
          << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">fields.h5:" << f.group << "/"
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
