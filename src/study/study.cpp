/// \file study.cpp
/// \brief Reading a study file (yaml-cpp) and expanding it into cases.
#include "study/study.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace slipscale::study {

namespace {

const char* const top_keys = "study, scene, set, grid, zip, seeds, derived, ranks_per_case";

[[noreturn]] void fail(const Study& s, const std::string& what) {
  throw StudyError("study '" + s.path + "': " + what);
}

std::string flow(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

/// A list axis: every entry of `node` (a map of key paths to non-empty lists).
std::vector<Axis> axes(const Study& s, const YAML::Node& node, const std::string& section) {
  std::vector<Axis> out;
  if (!node.IsMap())
    fail(s, "key '" + section + "' = " + flow(node) +
                ": must be a map of scene keys to lists of values, e.g. "
                "{loading.velocity: [1, 10, 100]}");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    const YAML::Node& v = kv.second;
    if (!v.IsSequence() || v.size() == 0)
      fail(s, "key '" + section + "." + key + "' = " + flow(v) +
                  ": must be a non-empty list of values for scene key '" + key + "'");
    Axis a{key, {}};
    for (const auto& x : v) a.values.push_back(flow(x));
    out.push_back(a);
  }
  return out;
}

std::vector<std::string> set_entries(const Study& s, const YAML::Node& node) {
  if (!node.IsMap())
    fail(s, "key 'set' = " + flow(node) +
                ": must be a map of scene keys to values, e.g. {loading.drag_time: 2.0}");
  std::vector<std::string> out;
  for (const auto& kv : node) out.push_back(kv.first.as<std::string>() + "=" + flow(kv.second));
  return out;
}

Derived derived_entry(const Study& s, const std::string& key, const YAML::Node& v) {
  const std::string where = "key 'derived." + key + "' = " + flow(v);
  if (!v.IsMap() || !v["from"] || !v["scale"])
    fail(s, where + ": must be {from: KEY, scale: NUMBER or [NUMBER, ...], round: BOOL}");
  for (const auto& kv : v) {
    const std::string k = kv.first.as<std::string>();
    if (k != "from" && k != "scale" && k != "round")
      fail(s, where + ": unknown key '" + k + "'; allowed: from, scale, round");
  }
  Derived d;
  d.key = key;
  d.from = v["from"].as<std::string>();
  try {
    if (v["scale"].IsSequence()) {
      d.list = true;
      for (const auto& x : v["scale"]) d.scale.push_back(x.as<double>());
    } else {
      d.scale.push_back(v["scale"].as<double>());
    }
    d.round = v["round"] ? v["round"].as<bool>() : false;
  } catch (const YAML::Exception&) {
    fail(s, where + ": scale must be a number or a list of numbers, round true or false");
  }
  if (d.scale.empty()) fail(s, where + ": scale must not be an empty list");
  return d;
}

void check_shape(const Study& s) {
  if (s.grid.empty() && s.zip.empty())
    fail(s,
         "no axis: give 'grid', 'zip' or 'seeds' (a study of one case is a scene: "
         "use 'slipscale run')");
  for (const Axis& a : s.zip)
    if (a.values.size() != s.zip.front().values.size())
      fail(s, "key 'zip." + a.key + "' has " + std::to_string(a.values.size()) + " values, 'zip." +
                  s.zip.front().key + "' " + std::to_string(s.zip.front().values.size()) +
                  ": zipped lists must have equal lengths");
  std::map<std::string, int> seen;
  for (const auto* list : {&s.zip, &s.grid})
    for (const Axis& a : *list)
      if (++seen[a.key] > 1) fail(s, "key '" + a.key + "' is swept twice");
  for (const Derived& d : s.derived) {
    if (!seen.count(d.from))
      fail(s, "key 'derived." + d.key + ".from' = " + d.from +
                  ": must be a swept key (in grid, zip or seeds)");
    if (seen.count(d.key)) fail(s, "key 'derived." + d.key + "': the key is swept already");
  }
  if (s.ranks_per_case < 1)
    fail(s, "key 'ranks_per_case' = " + std::to_string(s.ranks_per_case) +
                ": allowed: an integer >= 1");
}

void read_top(Study& s, const YAML::Node& root) {
  for (const auto& kv : root) {
    const std::string k = kv.first.as<std::string>();
    const YAML::Node& v = kv.second;
    if (k == "study") {
      s.name = v.as<std::string>();
    } else if (k == "scene") {
      const std::filesystem::path p(v.as<std::string>());
      s.scene =
          p.is_absolute() ? p.string() : (std::filesystem::path(s.path).parent_path() / p).string();
    } else if (k == "set") {
      s.sets = set_entries(s, v);
    } else if (k == "grid") {
      s.grid = axes(s, v, "grid");
    } else if (k == "zip") {
      s.zip = axes(s, v, "zip");
    } else if (k == "seeds") {
      const YAML::Node m = YAML::Load("{roughness.seed: " + flow(v) + "}");
      if (!v.IsSequence()) fail(s, "key 'seeds' = " + flow(v) + ": must be a list of integers");
      s.grid.push_back(axes(s, m, "seeds").front());
    } else if (k == "derived") {
      if (!v.IsMap()) fail(s, "key 'derived' = " + flow(v) + ": must be a map of scene keys");
      for (const auto& d : v)
        s.derived.push_back(derived_entry(s, d.first.as<std::string>(), d.second));
    } else if (k == "ranks_per_case") {
      try {
        s.ranks_per_case = v.as<int>();
      } catch (const YAML::Exception&) {
        fail(s, "key 'ranks_per_case' = " + flow(v) + ": allowed: an integer >= 1");
      }
    } else {
      fail(s, "unknown key '" + k + "'; allowed: " + top_keys);
    }
  }
}

/// The value of a derived key from the case's value of its `from` key.
std::string derive(const Derived& d, const std::string& from_value) {
  double x = 0.0;
  try {
    x = YAML::Load(from_value).as<double>();
  } catch (const YAML::Exception&) {
    throw StudyError("key 'derived." + d.key + "': its key '" + d.from + "' = " + from_value +
                     " is not a number");
  }
  auto one = [&](double c) {
    const double v = c * x;
    std::ostringstream o;
    o.precision(17);
    if (d.round)
      o << static_cast<long>(std::lround(v));
    else
      o << v;
    return o.str();
  };
  if (!d.list) return one(d.scale.front());
  std::string out = "[";
  for (size_t i = 0; i < d.scale.size(); ++i) out += (i ? ", " : "") + one(d.scale[i]);
  return out + "]";
}

}  // namespace

Study read_study(const std::string& path, const std::vector<std::string>& sets) {
  Study s;
  s.path = path;
  std::ifstream in(path);
  if (!in) throw StudyError("study '" + path + "': cannot open the file for reading");
  std::stringstream buf;
  buf << in.rdbuf();
  s.text = buf.str();
  YAML::Node root;
  try {
    root = YAML::Load(s.text);
  } catch (const YAML::Exception& e) {
    fail(s, "not valid YAML (" + e.msg + ", line " + std::to_string(e.mark.line + 1) + ")");
  }
  if (!root.IsMap()) fail(s, "must be a map with keys " + std::string(top_keys));
  s.name = std::filesystem::path(path).stem().string();
  try {
    read_top(s, root);
  } catch (const YAML::Exception& e) {
    fail(s,
         "a value of the wrong kind (" + e.msg + ", line " + std::to_string(e.mark.line + 1) + ")");
  }
  if (s.scene.empty()) fail(s, "key 'scene' is missing: the base scene file");
  for (const std::string& kv : sets) s.sets.push_back(kv);
  check_shape(s);
  return s;
}

std::vector<std::string> swept_keys(const Study& s) {
  std::vector<std::string> keys;
  for (const Axis& a : s.zip) keys.push_back(a.key);
  for (const Axis& a : s.grid) keys.push_back(a.key);
  for (const Derived& d : s.derived) keys.push_back(d.key);
  return keys;
}

std::vector<Case> expand_cases(const Study& s) {
  const size_t nz = s.zip.empty() ? 1 : s.zip.front().values.size();
  size_t ng = 1;
  for (const Axis& a : s.grid) ng *= a.values.size();
  std::vector<Case> cases;
  for (size_t z = 0; z < nz; ++z)
    for (size_t g = 0; g < ng; ++g) {
      Case c;
      c.index = static_cast<int>(cases.size());
      char id[16];
      std::snprintf(id, sizeof id, "c%04d", c.index + 1);
      c.id = id;
      for (const Axis& a : s.zip) c.swept.emplace_back(a.key, a.values[z]);
      size_t rest = g, stride = ng;
      for (const Axis& a : s.grid) {
        stride /= a.values.size();
        c.swept.emplace_back(a.key, a.values[rest / stride]);
        rest %= stride;
      }
      for (const Derived& d : s.derived) {  // check_shape: `from` is swept
        const auto from = std::find_if(c.swept.begin(), c.swept.end(),
                                       [&](const auto& kv) { return kv.first == d.from; });
        const std::string value = from->second;  // emplace_back may move the vector
        c.swept.emplace_back(d.key, derive(d, value));
      }
      c.overrides = s.sets;
      for (const auto& [k, v] : c.swept) c.overrides.push_back(k + "=" + v);
      cases.push_back(c);
    }
  return cases;
}

}  // namespace slipscale::study
