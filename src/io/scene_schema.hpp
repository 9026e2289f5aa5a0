#pragma once
/// \file scene_schema.hpp
/// \brief The scene schema: every key declared once, with its type, default, allowed values,
/// help and where its value goes in the Scene (io/ internal: scene.cpp and the validator use it).
///
/// Defaults are read from a default-constructed Scene (the option structs' initializers), so
/// the schema never repeats a value; a key without a default is computed from others (its help
/// says how) or optional.

#include <Teuchos_ParameterList.hpp>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "io/scene.hpp"

namespace slipscale::io::schema {

enum class Type { real, integer, wide_integer, boolean, string, int_pair, map, verbatim };

/// \brief Allowed numeric values: [lo, hi], or (lo, hi] when lo_open.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
};
Range any();
Range positive();                                                             ///< > 0
Range non_negative();                                                         ///< >= 0
Range between(double lo, double hi);                                          ///< [lo, hi]
Range above(double lo, double hi = std::numeric_limits<double>::infinity());  ///< (lo, hi]

/// \brief Writes a key's validated value (entry `name` of its section list) into the scene.
using Apply = std::function<void(Scene&, const Teuchos::ParameterList&, const std::string&)>;

struct Key {
  std::string path;  ///< full dotted path
  Type type;
  std::string def;  ///< default as YAML text ("" = none: computed or optional)
  Range range;
  std::vector<std::string> allowed;  ///< strings: the allowed values
  std::string help;
  Apply apply;  ///< empty for sections
};

/// \brief A field of the scene that a key writes, and reads for its default.
template <class T>
struct Field {
  std::function<T(const Scene&)> get;
  std::function<void(Scene&, const T&)> set;
};
template <class A, class T>
Field<T> field(A Scene::*a, T A::*b) {
  return {[=](const Scene& s) { return s.*a.*b; }, [=](Scene& s, const T& v) { s.*a.*b = v; }};
}
template <class A, class B, class T>
Field<T> field(A Scene::*a, B A::*b, T B::*c) {
  return {[=](const Scene& s) { return s.*a.*b.*c; },
          [=](Scene& s, const T& v) { s.*a.*b.*c = v; }};
}

/// \brief The list of keys, built by one call per key.
class Schema {
 public:
  Schema& section(const std::string& path, const std::string& help);
  Schema& real(const std::string& path, Field<double> f, Range r, const std::string& help);
  /// A real without a default: `set` runs only when the scene gives it.
  Schema& real(const std::string& path, std::function<void(Scene&, double)> set, Range r,
               const std::string& help);
  Schema& integer(const std::string& path, Field<int> f, Range r, const std::string& help);
  Schema& wide_integer(const std::string& path, Field<long long> f, Range r,
                       const std::string& help);
  Schema& boolean(const std::string& path, Field<bool> f, const std::string& help);
  Schema& choice(const std::string& path, const std::string& def,
                 const std::vector<std::string>& allowed, const std::string& help,
                 std::function<void(Scene&, const std::string&)> set);
  Schema& text(const std::string& path, const std::string& help,
               std::function<void(Scene&, const std::string&)> set);
  Schema& int_pair(const std::string& path, std::array<int, 2> def, Range r,
                   const std::string& help, std::function<void(Scene&, int, int)> set);
  Schema& verbatim(const std::string& path, const std::string& help,
                   std::function<void(Scene&, const Teuchos::ParameterList&)> set);

  const std::vector<Key>& keys() const { return keys_; }
  const Key* find(const std::string& path) const;
  /// \brief The direct children of a section, comma separated (for "allowed here").
  std::string children_of(const std::string& parent) const;

 private:
  Schema& add(Key k);
  std::vector<Key> keys_;
};

/// \brief The scene schema (built once).
const Schema& scene_schema();

std::string type_name(Type t);
/// \brief What a key allows, e.g. "> 0", "[1, 4]", "flat, unilateral".
std::string range_text(const Key& k);
/// \brief The shortest text that reads back as exactly v.
std::string number_text(double v);

}  // namespace slipscale::io::schema
