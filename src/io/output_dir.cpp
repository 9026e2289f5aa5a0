#include "io/output_dir.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace slipscale::io {

namespace fs = std::filesystem;

const std::vector<std::string>& run_output_files() {
  static const std::vector<std::string> files = {
      "scene.yaml",        "summary.json",
      "series.csv",        "series_columns.csv",
      "newton.log",        "timings.txt",
      "sliding.png",       "compression.png",
      "results.txt",       "checkpoint.h5",
      "checkpoint.h5.tmp", "fields.h5" /* an earlier version's */,
      "fields.xdmf",       "fields-slave_face.xdmf",
      "fields.png"};
  return files;
}

std::string default_output_dir(const std::string& name, const std::vector<std::string>& sets) {
  if (sets.empty()) return "results/" + name;
  std::uint32_t h = 2166136261u;  // FNV-1a over the --set strings, in order
  for (const std::string& s : sets)
    for (unsigned char c : s + '\n') h = (h ^ c) * 16777619u;
  std::ostringstream o;
  o << "results/" << name << "-" << std::hex << std::setw(8) << std::setfill('0') << h;
  return o.str();
}

void prepare_output_dir(const std::string& dir, bool force) {
  const std::string where = "output directory '" + dir + "'";
  std::error_code ec;
  for (fs::path p = fs::path(dir); !p.empty(); p = p.parent_path()) {
    if (fs::exists(p, ec) && !fs::is_directory(p, ec))
      throw OutputError(where + ": '" + p.string() + "' is a file, not a directory");
    if (p == p.parent_path()) break;
  }
  fs::create_directories(dir, ec);
  if (ec) throw OutputError(where + ": cannot be created (" + ec.message() + ")");
  std::vector<std::string> found;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    found.push_back(entry.path().filename());
  if (ec) throw OutputError(where + ": cannot be read (" + ec.message() + ")");
  if (!found.empty() && !force)
    throw OutputError(
        where + " is not empty (it holds '" + found.front() + "'" +
        (found.size() > 1 ? " and " + std::to_string(found.size() - 1) + " more" : "") +
        "); give another --out, or --force to replace an earlier run's outputs");
  if (force) {
    for (const std::string& f : run_output_files()) {
      fs::remove(fs::path(dir) / f, ec);
      if (ec) throw OutputError(where + ": cannot remove '" + f + "' (" + ec.message() + ")");
    }
    fs::remove_all(fs::path(dir) / "fields", ec);  // the field frames
    if (ec) throw OutputError(where + ": cannot remove 'fields/' (" + ec.message() + ")");
  }
  const fs::path probe = fs::path(dir) / ".slipscale-write-test";
  {
    std::ofstream out(probe);
    if (!(out << "x") || !(out.flush()))
      throw OutputError(where + ": cannot write there (permission or space)");
  }
  fs::remove(probe, ec);
}

void write_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw OutputError("cannot write '" + tmp + "'");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw OutputError("cannot rename '" + tmp + "' to '" + path + "'");
}

}  // namespace slipscale::io
