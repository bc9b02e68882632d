// Strict reading of one JSON object of a scene file: values of the expected types, and
// every key nobody asked for named as an error ("camera.fovv: unknown key").
#pragma once

#include <cmath>
#include <set>
#include <string>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "scene/scene_enums.hpp"

namespace voltra {

using json = nlohmann::json;

inline std::string describe(const json& value) {
  switch (value.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    default: return "a number";
  }
}

// Reads one JSON object, remembering which keys were consumed so that finish() can
// name any key nobody asked for.
class ObjectReader {
 public:
  ObjectReader(const json& object, std::string path) : object_(object), path_(std::move(path)) {
    if (!object_.is_object()) fail(where(), ": expected an object, got ", describe(object_));
  }

  bool has(const std::string& key) const { return object_.contains(key); }
  const json& raw(const std::string& key) {
    used_.insert(key);
    return object_.at(key);
  }
  std::string child(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  double number(const std::string& key, double fallback) {
    return has(key) ? numberValue(raw(key), child(key)) : fallback;
  }
  double requireNumber(const std::string& key) {
    if (!has(key)) fail(child(key), ": missing");
    return numberValue(raw(key), child(key));
  }
  int integer(const std::string& key, int fallback) { return has(key) ? integerValue(raw(key), child(key)) : fallback; }
  bool boolean(const std::string& key, bool fallback) {
    if (!has(key)) return fallback;
    const json& v = raw(key);
    if (!v.is_boolean()) fail(child(key), ": expected true or false, got ", describe(v));
    return v.get<bool>();
  }
  std::string string(const std::string& key, const std::string& fallback) {
    if (!has(key)) return fallback;
    const json& v = raw(key);
    if (!v.is_string()) fail(child(key), ": expected a string, got ", describe(v));
    return v.get<std::string>();
  }
  template <int N>
  glm::vec<N, double> vector(const std::string& key, glm::vec<N, double> fallback) {
    return has(key) ? vectorValue<N>(raw(key), child(key)) : fallback;
  }
  // One of the names of `Enum` (scene_enums.hpp).
  template <typename Enum>
  Enum choice(const std::string& key, Enum fallback) {
    if (!has(key)) return fallback;
    const std::string value = string(key, "");
    if (const auto chosen = valueNamed<Enum>(value)) return *chosen;
    fail(child(key), ": \"", value, "\" is not one of ", quotedNames<Enum>());
  }

  void finish() const {
    for (const auto& [key, value] : object_.items()) {
      if (!used_.count(key)) fail(child(key), ": unknown key");
    }
  }

  static double numberValue(const json& v, const std::string& path) {
    if (!v.is_number()) fail(path, ": expected a number, got ", describe(v));
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(path, ": must be finite");
    return d;
  }
  static int integerValue(const json& v, const std::string& path) {
    const double d = numberValue(v, path);
    if (d != std::floor(d) || std::abs(d) > 2147483647.0) fail(path, ": expected an integer, got ", d);
    return static_cast<int>(d);
  }
  template <int N>
  static glm::vec<N, double> vectorValue(const json& v, const std::string& path) {
    if (!v.is_array() || v.size() != N) fail(path, ": expected an array of ", N, " numbers, got ", describe(v));
    glm::vec<N, double> result;
    for (int i = 0; i < N; ++i) result[i] = numberValue(v[i], path + "[" + std::to_string(i) + "]");
    return result;
  }

 private:
  std::string where() const { return path_.empty() ? "scene" : path_; }
  const json& object_;
  std::string path_;
  std::set<std::string> used_;
};

inline void require(bool condition, const std::string& path, const std::string& message) {
  if (!condition) fail(path, ": ", message);
}

}  // namespace voltra
