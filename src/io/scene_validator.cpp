#include "io/scene_validator.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "io/scene_schema.hpp"

namespace slipscale::io {

namespace {

using schema::Key;
using schema::Type;

class Validator {
 public:
  explicit Validator(std::string origin) : origin_(std::move(origin)) {}

  /// Walk a mapping node at `parent`, converting into pl.
  void walk(const YAML::Node& node, const std::string& parent, Teuchos::ParameterList& pl) const {
    if (!node.IsMap()) fail(parent.empty() ? "(top level)" : parent, text(node), "not a mapping");
    std::set<std::string> seen;
    for (const auto& kv : node) {
      const std::string name = kv.first.as<std::string>();
      const std::string path = parent.empty() ? name : parent + "." + name;
      if (!seen.insert(name).second) fail(path, "", "given twice; allowed: once");
      const Key* k = schema::scene_schema().find(path);
      if (k == nullptr)
        fail(path, "", "unknown key; allowed here: " + schema::scene_schema().children_of(parent));
      convert(*k, name, kv.second, pl);
    }
  }

  /// Fill the default of every key not given.
  void defaults(Teuchos::ParameterList& root) const {
    for (const Key& k : schema::scene_schema().keys()) {
      if (k.def.empty() || k.type == Type::map) continue;
      Teuchos::ParameterList* pl = &root;
      std::string rest = k.path;
      size_t dot;
      while ((dot = rest.find('.')) != std::string::npos) {
        pl = &pl->sublist(rest.substr(0, dot));
        rest = rest.substr(dot + 1);
      }
      if (!pl->isParameter(rest)) convert(k, rest, YAML::Load(k.def), *pl);
    }
  }

 private:
  [[noreturn]] void fail(const std::string& path, const std::string& value,
                         const std::string& what) const {
    std::ostringstream msg;
    msg << "scene '" << origin_ << "': key '" << path << "'";
    if (!value.empty()) msg << " = " << value;
    msg << ": " << what;
    throw SceneError(msg.str());
  }

  static std::string text(const YAML::Node& n) {
    if (n.IsScalar()) return n.Scalar();
    YAML::Emitter e;
    e << YAML::Flow << n;
    return e.c_str();
  }

  double as_real(const Key& k, const YAML::Node& n) const {
    double v;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v))
      fail(k.path, text(n),
           "not " + schema::type_name(Type::real) + "; allowed: " + schema::range_text(k));
    check_range(k, n, v);
    return v;
  }

  long long as_integer(const Key& k, const YAML::Node& n) const {
    long long v;
    if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v))
      fail(k.path, text(n), "not an integer; allowed: " + schema::range_text(k));
    check_range(k, n, static_cast<double>(v));
    return v;
  }

  void check_range(const Key& k, const YAML::Node& n, double v) const {
    const auto& r = k.range;
    const bool bad = v < r.lo || v > r.hi || (r.lo_open && v == r.lo);
    if (bad) fail(k.path, text(n), "out of range; allowed: " + schema::range_text(k));
  }

  void convert(const Key& k, const std::string& name, const YAML::Node& n,
               Teuchos::ParameterList& pl) const;
  void verbatim(const YAML::Node& n, const std::string& path, Teuchos::ParameterList& pl) const;

  std::string origin_;
};

void Validator::convert(const Key& k, const std::string& name, const YAML::Node& n,
                        Teuchos::ParameterList& pl) const {
  switch (k.type) {
    case Type::map:
      walk(n, k.path, pl.sublist(name));
      break;
    case Type::verbatim:
      if (!n.IsMap()) fail(k.path, text(n), "not a mapping");
      verbatim(n, k.path, pl.sublist(name));
      break;
    case Type::real:
      pl.set(name, as_real(k, n));
      break;
    case Type::integer:
      pl.set(name, static_cast<int>(as_integer(k, n)));
      break;
    case Type::wide_integer:
      pl.set(name, as_integer(k, n));
      break;
    case Type::boolean: {
      bool v;
      if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v))
        fail(k.path, text(n), "not true or false");
      pl.set(name, v);
      break;
    }
    case Type::string: {
      if (!n.IsScalar()) fail(k.path, text(n), "not a string");
      const std::string v = n.Scalar();
      if (!k.allowed.empty() && std::find(k.allowed.begin(), k.allowed.end(), v) == k.allowed.end())
        fail(k.path, v, "not allowed; allowed: " + schema::range_text(k));
      pl.set(name, v);
      break;
    }
    case Type::int_pair: {
      if (!n.IsSequence() || n.size() != 2)
        fail(k.path, text(n),
             "not a list of two integers; allowed: [N_X, N_Y], each " + schema::range_text(k));
      Teuchos::Array<int> a(2);
      for (int i = 0; i < 2; ++i) a[i] = static_cast<int>(as_integer(k, n[i]));
      pl.set(name, a);
      break;
    }
  }
}

/// Solver sublists: passed through with scalar type inference.
void Validator::verbatim(const YAML::Node& n, const std::string& path,
                         Teuchos::ParameterList& pl) const {
  std::set<std::string> seen;
  for (const auto& kv : n) {
    const std::string name = kv.first.as<std::string>();
    const YAML::Node& v = kv.second;
    if (!seen.insert(name).second) fail(path + "." + name, "", "given twice; allowed: once");
    if (v.IsMap()) {
      verbatim(v, path + "." + name, pl.sublist(name));
    } else if (v.IsScalar()) {
      long long i;
      double d;
      bool b;
      if (YAML::convert<long long>::decode(v, i))
        pl.set(name, static_cast<int>(i));
      else if (YAML::convert<double>::decode(v, d))
        pl.set(name, d);
      else if (YAML::convert<bool>::decode(v, b))
        pl.set(name, b);
      else
        pl.set(name, v.Scalar());
    } else {
      fail(path + "." + name, text(v), "solver parameters must be scalars or mappings");
    }
  }
}

}  // namespace

void validate_scene(const YAML::Node& root, const std::string& origin, Teuchos::ParameterList& pl) {
  Validator v(origin);
  v.walk(root, "", pl);
  v.defaults(pl);
}

}  // namespace slipscale::io
