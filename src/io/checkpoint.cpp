#include "io/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "io/command_line.hpp"
#include "io/h5_file.hpp"

namespace slipscale::io {

namespace {

constexpr const char* format = "slipscale-checkpoint-1";

std::uint64_t fnv1a(const std::map<std::string, std::vector<double>>& sections) {
  std::uint64_t h = 1469598103934665603ULL;
  auto add = [&](const void* p, size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 1099511628211ULL;
  };
  for (const auto& [name, v] : sections) {
    add(name.data(), name.size());
    add(v.data(), v.size() * sizeof(double));
  }
  return h;
}

std::vector<double> halves(std::uint64_t h) {
  return {static_cast<double>(h >> 32), static_cast<double>(h & 0xffffffffULL)};
}

std::string sizes_text(const std::map<std::string, long long>& sizes) {
  std::ostringstream s;
  for (const auto& [name, n] : sizes) s << name << "=" << n << "\n";
  return s.str();
}

std::map<std::string, long long> parse_sizes(const std::string& text) {
  std::map<std::string, long long> sizes;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto eq = line.rfind('=');
    if (eq != std::string::npos) sizes[line.substr(0, eq)] = std::stoll(line.substr(eq + 1));
  }
  return sizes;
}

/// Flush a closed file's data and its directory entry to disk (rank 0, before the rename).
void sync_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

std::string directory_of(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

std::string broadcast_text(MPI_Comm comm, std::string text) {
  long long n = static_cast<long long>(text.size());
  MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, comm);
  text.resize(static_cast<size_t>(n));
  MPI_Bcast(text.data(), static_cast<int>(n), MPI_CHAR, 0, comm);
  return text;
}

void write_file(MPI_Comm comm, const std::string& tmp, const CheckpointData& d) {
  H5File f(tmp, H5File::Mode::create, comm);
  f.set_attribute("/", "format", std::string(format));
  f.set_attribute("/", "code_version", version_text());
  f.set_attribute("/", "scene", d.scene);
  f.set_attribute("/", "ranks", static_cast<long long>(d.ranks));
  f.set_attribute("/", "next_step", d.next_step);
  f.set_attribute("/", "steps", d.steps);
  f.set_attribute("/", "time_us", d.time);
  f.set_attribute("/", "wall_seconds", d.wall_seconds);
  f.set_attribute("/", "file_sizes", broadcast_text(comm, sizes_text(d.file_sizes)));
  std::string names;
  for (const auto& [name, v] : d.sections) {
    names += name + "\n";
    f.write_rank_blocks("/" + name, v);
  }
  f.set_attribute("/", "sections", names);
  f.write_rank_blocks("/checksum", halves(fnv1a(d.sections)));
  f.close();
}

}  // namespace

std::string checkpoint_path(const std::string& dir) {
  return dir + "/checkpoint.h5";
}

void write_checkpoint(MPI_Comm comm, const std::string& path, const CheckpointData& d) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const std::string tmp = path + ".tmp";
  try {
    write_file(comm, tmp, d);
  } catch (const H5Error& e) {
    throw CheckpointError(std::string("checkpoint not written: ") + e.what());
  }
  int ok = 1;
  if (rank == 0) {
    sync_file(tmp);
    ok = std::rename(tmp.c_str(), path.c_str()) == 0 ? 1 : 0;
    sync_file(directory_of(path));
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, comm);
  if (!ok) throw CheckpointError("cannot rename '" + tmp + "' to '" + path + "'");
}

namespace {

void check_header(const H5File& f, const std::string& path, const std::string& scene_content,
                  int ranks) {
  if (f.string_attribute("/", "format") != format)
    throw CheckpointError("'" + path + "' is not a slipscale checkpoint (format '" +
                          f.string_attribute("/", "format") + "', expected '" + format + "')");
  const long long written = f.integer_attribute("/", "ranks");
  if (written != ranks)
    throw CheckpointError("checkpoint '" + path + "' was written by " + std::to_string(written) +
                          " rank(s); this run has " + std::to_string(ranks) +
                          ": restart with the same number");
  const std::string scene = f.string_attribute("/", "scene");
  if (scene != scene_content) {
    std::istringstream a(scene), b(scene_content);
    std::string la, lb;
    int line = 0;
    while (true) {
      ++line;
      const bool ga = static_cast<bool>(std::getline(a, la));
      const bool gb = static_cast<bool>(std::getline(b, lb));
      if (!ga || !gb || la != lb) break;
    }
    throw CheckpointError("checkpoint '" + path + "' was written for another scene (line " +
                          std::to_string(line) + ": checkpoint '" + la + "', this scene '" + lb +
                          "')");
  }
}

}  // namespace

CheckpointData read_checkpoint(MPI_Comm comm, const std::string& path,
                               const std::string& scene_content) {
  CheckpointData d;
  MPI_Comm_size(comm, &d.ranks);
  if (::access(path.c_str(), R_OK) != 0)
    throw CheckpointError("no checkpoint '" + path + "' to continue from (missing or unreadable)");
  try {
    H5File f(path, H5File::Mode::read, comm);
    check_header(f, path, scene_content, d.ranks);
    d.scene = scene_content;
    d.next_step = f.integer_attribute("/", "next_step");
    d.steps = f.integer_attribute("/", "steps");
    d.time = f.real_attribute("/", "time_us");
    d.wall_seconds = f.real_attribute("/", "wall_seconds");
    d.file_sizes = parse_sizes(f.string_attribute("/", "file_sizes"));
    std::istringstream names(f.string_attribute("/", "sections"));
    std::string name;
    while (std::getline(names, name)) d.sections[name] = f.read_rank_block("/" + name);
    if (f.read_rank_block("/checksum") != halves(fnv1a(d.sections)))
      throw CheckpointError("checkpoint '" + path + "' fails its checksum (damaged file)");
  } catch (const H5Error& e) {
    throw CheckpointError(std::string("checkpoint unusable: ") + e.what());
  }
  return d;
}

bool checkpoint_matches(const std::string& path, const std::string& scene_content, int ranks) {
  if (::access(path.c_str(), R_OK) != 0) return false;
  try {
    H5File f(path, H5File::Mode::read, MPI_COMM_SELF);
    check_header(f, path, scene_content, ranks);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace slipscale::io
