#include "io/scene_schema.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace slipscale::io::schema {

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();
const Scene& defaults() {
  static const Scene d;
  return d;
}
}  // namespace

Range any() {
  return {};
}
Range positive() {
  return {0.0, inf, true};
}
Range non_negative() {
  return {0.0, inf, false};
}
Range between(double lo, double hi) {
  return {lo, hi, false};
}
Range above(double lo, double hi) {
  return {lo, hi, true};
}

std::string number_text(double v) {
  for (int p = 6; p <= 17; ++p) {
    std::ostringstream s;
    s << std::setprecision(p) << v;
    if (std::stod(s.str()) == v) return s.str();
  }
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

Schema& Schema::add(Key k) {
  keys_.push_back(std::move(k));
  return *this;
}

Schema& Schema::section(const std::string& path, const std::string& help) {
  return add({path, Type::map, "", {}, {}, help, {}});
}

Schema& Schema::real(const std::string& path, Field<double> f, Range r, const std::string& help) {
  auto set = f.set;
  return add({path,
              Type::real,
              number_text(f.get(defaults())),
              r,
              {},
              help,
              [set](Scene& s, const Teuchos::ParameterList& p, const std::string& n) {
                set(s, p.get<double>(n));
              }});
}

Schema& Schema::real(const std::string& path, std::function<void(Scene&, double)> set, Range r,
                     const std::string& help) {
  return add({path,
              Type::real,
              "",
              r,
              {},
              help,
              [set](Scene& s, const Teuchos::ParameterList& p, const std::string& n) {
                set(s, p.get<double>(n));
              }});
}

Schema& Schema::integer(const std::string& path, Field<int> f, Range r, const std::string& help) {
  auto set = f.set;
  return add({path,
              Type::integer,
              std::to_string(f.get(defaults())),
              r,
              {},
              help,
              [set](Scene& s, const Teuchos::ParameterList& p, const std::string& n) {
                set(s, p.get<int>(n));
              }});
}

Schema& Schema::wide_integer(const std::string& path, Field<long long> f, Range r,
                             const std::string& help) {
  auto set = f.set;
  return add({path,
              Type::wide_integer,
              std::to_string(f.get(defaults())),
              r,
              {},
              help,
              [set](Scene& s, const Teuchos::ParameterList& p, const std::string& n) {
                set(s, p.get<long long>(n));
              }});
}

Schema& Schema::boolean(const std::string& path, Field<bool> f, const std::string& help) {
  auto set = f.set;
  return add({path,
              Type::boolean,
              f.get(defaults()) ? "true" : "false",
              {},
              {},
              help,
              [set](Scene& s, const Teuchos::ParameterList& p, const std::string& n) {
                set(s, p.get<bool>(n));
              }});
}

Schema& Schema::choice(const std::string& path, const std::string& def,
                       const std::vector<std::string>& allowed, const std::string& help,
                       std::function<void(Scene&, const std::string&)> set) {
  return add({path,
              Type::string,
              def,
              {},
              allowed,
              help,
              [set](Scene& s, const Teuchos::ParameterList& p, const std::string& n) {
                set(s, p.get<std::string>(n));
              }});
}

Schema& Schema::text(const std::string& path, const std::string& help,
                     std::function<void(Scene&, const std::string&)> set) {
  return choice(path, "", {}, help, std::move(set));
}

Schema& Schema::int_pair(const std::string& path, std::array<int, 2> def, Range r,
                         const std::string& help, std::function<void(Scene&, int, int)> set) {
  const std::string text = "[" + std::to_string(def[0]) + ", " + std::to_string(def[1]) + "]";
  return add({path,
              Type::int_pair,
              text,
              r,
              {},
              help,
              [set](Scene& s, const Teuchos::ParameterList& p, const std::string& n) {
                const auto a = p.get<Teuchos::Array<int>>(n);
                set(s, a[0], a[1]);
              }});
}

Schema& Schema::verbatim(const std::string& path, const std::string& help,
                         std::function<void(Scene&, const Teuchos::ParameterList&)> set) {
  return add({path,
              Type::verbatim,
              "",
              {},
              {},
              help,
              [set](Scene& s, const Teuchos::ParameterList& p, const std::string& n) {
                set(s, p.sublist(n));
              }});
}

const Key* Schema::find(const std::string& path) const {
  for (const Key& k : keys_)
    if (k.path == path) return &k;
  return nullptr;
}

std::string Schema::children_of(const std::string& parent) const {
  std::string out;
  const std::string prefix = parent.empty() ? "" : parent + ".";
  for (const Key& k : keys_) {
    if (k.path.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = k.path.substr(prefix.size());
    if (rest.empty() || rest.find('.') != std::string::npos) continue;
    out += (out.empty() ? "" : ", ") + rest;
  }
  return out;
}

std::string type_name(Type t) {
  switch (t) {
    case Type::real:
      return "a number";
    case Type::integer:
    case Type::wide_integer:
      return "an integer";
    case Type::boolean:
      return "true or false";
    case Type::string:
      return "a string";
    case Type::int_pair:
      return "a list of two integers";
    case Type::map:
    case Type::verbatim:
      return "a mapping";
  }
  return "";
}

std::string range_text(const Key& k) {
  std::ostringstream s;
  if (!k.allowed.empty()) {
    for (size_t i = 0; i < k.allowed.size(); ++i) s << (i ? ", " : "") << k.allowed[i];
    return s.str();
  }
  const Range& r = k.range;
  const bool has_lo = std::isfinite(r.lo), has_hi = std::isfinite(r.hi);
  if (has_lo && has_hi) {
    s << (r.lo_open ? "(" : "[") << r.lo << ", " << r.hi << "]";
  } else if (has_lo) {
    s << (r.lo_open ? "> " : ">= ") << r.lo;
  } else if (has_hi) {
    s << "<= " << r.hi;
  } else {
    s << type_name(k.type);
  }
  return s.str();
}

}  // namespace slipscale::io::schema
