#include "io/resolved_scene.hpp"

#include <yaml-cpp/yaml.h>

#include <sstream>

#include "io/scene_schema.hpp"

namespace slipscale::io {

namespace {

std::vector<std::string> split(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  return parts;
}

/// The list holding a key's entry, walking its dotted path (null if a section is absent).
const Teuchos::ParameterList* section_of(const Teuchos::ParameterList& root,
                                         const std::vector<std::string>& parts) {
  const Teuchos::ParameterList* pl = &root;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    if (!pl->isSublist(parts[i])) return nullptr;
    pl = &pl->sublist(parts[i]);
  }
  return pl;
}

void emit_list(YAML::Emitter& e, const Teuchos::ParameterList& pl) {
  e << YAML::BeginMap;
  for (auto it = pl.begin(); it != pl.end(); ++it) {
    const std::string& name = pl.name(it);
    const Teuchos::ParameterEntry& entry = pl.entry(it);
    e << YAML::Key << name << YAML::Value;
    if (entry.isList()) {
      emit_list(e, pl.sublist(name));
    } else {
      std::ostringstream v;
      v << entry.getAny(false);
      e << v.str();
    }
  }
  e << YAML::EndMap;
}

/// The value of a key without a default that the scene did not give: what the run computed.
std::string computed_value(const Scene& s, const std::string& path) {
  const auto parts = split(path);
  if (parts.size() == 3 && parts[0] == "material") {
    const int b = parts[1] == "slave" ? 0 : 1;
    const auto& m = s.materials[b];
    const std::string& k = parts[2];
    const double v = k == "mu_oe"           ? m.law.mu_e
                     : k == "kappa_oe"      ? m.law.kappa_e
                     : k == "mu_ov"         ? m.law.mu_v
                     : k == "kappa_ov"      ? m.law.kappa_v
                     : k == "eta"           ? m.law.eta0
                     : k == "temperature_C" ? m.theta - 273.15
                                            : 0.0;
    return schema::number_text(v);
  }
  return "";
}

void emit_value(YAML::Emitter& e, const Scene& s, const schema::Key& k,
                const Teuchos::ParameterList* pl, const std::string& name) {
  // The solver lists as the solvers receive them (defaults filled in).
  if (k.path == "solver.linear") return emit_list(e, s.linear_solver);
  if (k.path == "thermal.linear") return emit_list(e, s.thermal.linear);
  if (pl == nullptr || !pl->isParameter(name)) {
    e << computed_value(s, k.path);
    return;
  }
  const Teuchos::ParameterEntry& entry = pl->getEntry(name);
  if (k.type == schema::Type::verbatim) {
    emit_list(e, pl->sublist(name));
  } else if (k.type == schema::Type::real) {
    e << schema::number_text(pl->get<double>(name));
  } else if (k.type == schema::Type::int_pair) {
    const auto a = pl->get<Teuchos::Array<int>>(name);
    e << YAML::Flow << YAML::BeginSeq << a[0] << a[1] << YAML::EndSeq;
  } else if (k.type == schema::Type::boolean) {
    e << (pl->get<bool>(name) ? "true" : "false");
  } else {
    std::ostringstream v;
    v << entry.getAny(false);
    e << v.str();
  }
}

}  // namespace

std::string resolved_scene_yaml(const Scene& scene, const std::string& header_comment) {
  YAML::Emitter e;
  if (!header_comment.empty()) e << YAML::Comment(header_comment) << YAML::Newline;
  e << YAML::BeginMap;
  std::vector<std::string> open;  // the sections open in the emitter
  for (const schema::Key& k : schema::scene_schema().keys()) {
    if (k.type == schema::Type::map) continue;
    const auto parts = split(k.path);
    size_t common = 0;
    while (common < open.size() && common + 1 < parts.size() && open[common] == parts[common])
      ++common;
    for (; open.size() > common; open.pop_back()) e << YAML::EndMap;
    for (size_t i = common; i + 1 < parts.size(); ++i) {
      e << YAML::Key << parts[i] << YAML::Value << YAML::BeginMap;
      open.push_back(parts[i]);
    }
    e << YAML::Key << parts.back() << YAML::Value;
    emit_value(e, scene, k, section_of(scene.parameters, parts), parts.back());
    auto src = scene.sources.find(k.path);
    if (src != scene.sources.end()) e << YAML::Comment(src->second);
  }
  for (; !open.empty(); open.pop_back()) e << YAML::EndMap;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

std::string yaml_content(const std::string& yaml) {
  return YAML::Dump(YAML::Load(yaml));
}

std::string scene_content(const Scene& scene) {
  return yaml_content(resolved_scene_yaml(scene));
}

}  // namespace slipscale::io
