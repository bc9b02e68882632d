#include "study/sweep.hpp"

#include <algorithm>
#include <set>

#include "core/error.hpp"

namespace voltra::app {
namespace {

std::string trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return "";
  const auto last = text.find_last_not_of(" \t");
  return std::string(text.substr(first, last - first + 1));
}

std::string numberText(double value) { return nlohmann::json(value).dump(); }

}  // namespace

std::vector<std::string> splitTopLevel(std::string_view list) {
  std::vector<std::string> parts;
  std::string current;
  std::vector<char> open;  // the closing brackets we wait for
  bool quoted = false;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const char c = list[i];
    if (quoted) {
      if (c == '\\' && i + 1 < list.size()) {
        current += c;
        current += list[++i];
        continue;
      }
      if (c == '"') quoted = false;
    } else if (c == '"') {
      quoted = true;
    } else if (c == '[' || c == '{') {
      open.push_back(c == '[' ? ']' : '}');
    } else if (c == ']' || c == '}') {
      if (open.empty() || open.back() != c) fail("'", std::string(list), "': unbalanced '", std::string(1, c), "'");
      open.pop_back();
    } else if (c == ',' && open.empty()) {
      parts.push_back(trim(current));
      current.clear();
      continue;
    }
    current += c;
  }
  if (quoted) fail("'", std::string(list), "': unterminated string");
  if (!open.empty()) fail("'", std::string(list), "': missing '", std::string(1, open.back()), "'");
  parts.push_back(trim(current));
  return parts;
}

Sweep parseSweep(const std::string& text) {
  const auto equals = text.find('=');
  if (equals == std::string::npos || equals == 0) fail("--sweep '", text, "': expected KEY=V1,V2,...");
  Sweep sweep{trim(std::string_view(text).substr(0, equals)), {}};
  if (sweep.key.empty()) fail("--sweep '", text, "': expected KEY=V1,V2,...");
  if (sweep.key.front() == '.' || sweep.key.back() == '.' || sweep.key.find("..") != std::string::npos) {
    fail("--sweep '", text, "': '", sweep.key, "' has an empty key component");
  }
  const std::string list = text.substr(equals + 1);
  if (trim(list).empty()) fail("--sweep '", text, "': no values after '='");
  try {
    sweep.values = splitTopLevel(list);
  } catch (const Error& error) {
    fail("--sweep ", error.what());
  }
  for (std::size_t i = 0; i < sweep.values.size(); ++i) {
    if (sweep.values[i].empty()) fail("--sweep '", text, "': value ", i + 1, " is empty");
  }
  std::set<std::string> seen;
  for (const auto& value : sweep.values) {
    if (!seen.insert(value).second) fail("--sweep '", text, "': value '", value, "' is listed twice");
  }
  if (sweep.key == "volume" || sweep.key.rfind("volume.", 0) == 0) {
    fail("--sweep '", text, "': a study renders one volume; run one study per volume");
  }
  return sweep;
}

const std::string* Configuration::find(std::string_view key) const {
  for (const auto& assignment : assignments) {
    if (assignment.key == key) return &assignment.value;
  }
  return nullptr;
}

Design cartesianDesign(const std::vector<Sweep>& sweeps) {
  Design design{"cartesian", {}, {}};
  std::size_t count = 1;
  for (const Sweep& sweep : sweeps) {
    if (std::find(design.keys.begin(), design.keys.end(), sweep.key) != design.keys.end()) {
      fail("--sweep ", sweep.key, " is given twice; list all its values in one --sweep");
    }
    design.keys.push_back(sweep.key);
    count *= sweep.values.size();
    if (count > kMaxConfigurations)
      fail("the sweeps make more than ", kMaxConfigurations, " configurations; narrow them");
  }
  // The first sweep varies slowest, so each method's steps stay together when step
  // comes last, and in the order given.
  design.configurations.resize(sweeps.empty() ? 0 : count);
  std::size_t stride = count;
  for (const Sweep& sweep : sweeps) {
    stride /= sweep.values.size();
    for (std::size_t i = 0; i < count; ++i) {
      design.configurations[i].assignments.push_back({sweep.key, sweep.values[(i / stride) % sweep.values.size()]});
    }
  }
  return design;
}

std::vector<std::string> defaultSteps() { return {"4", "2", "1", "0.5", "0.25", "0.125", "0.0625"}; }

Design defaultDesign(const Scene& base, const std::vector<std::string>& steps) {
  const bool composite = base.mode == BlendMode::kComposite;
  struct Factor {
    std::string key;
    std::string baseline;
    std::vector<std::string> alternatives;
  };
  std::vector<Factor> factors;
  const auto flip = [](bool value) { return std::string(value ? "false" : "true"); };
  factors.push_back({"jitter", base.jitter ? "true" : "false", {flip(base.jitter)}});
  // Every other value of an enumerated key, from its name table.
  const auto others = [](auto baseline) {
    std::vector<std::string> names;
    for (const auto& entry : enumTable<decltype(baseline)>()) {
      if (entry.value != baseline) names.emplace_back(entry.name);
    }
    return names;
  };
  factors.push_back({"interpolation", std::string(nameOf(base.interpolation)), others(base.interpolation)});
  if (composite) {
    factors.push_back({"classification", std::string(nameOf(base.classification)), others(base.classification)});
  }
  factors.push_back(
      {"empty_space_skipping", base.emptySpaceSkipping ? "true" : "false", {flip(base.emptySpaceSkipping)}});
  if (composite) {
    const std::string termination = base.earlyTermination ? numberText(*base.earlyTermination) : "false";
    Factor factor{"early_termination", termination, {}};
    for (std::string value : {"false", "0.95", "0.99", "0.999"}) {
      if (value != termination) factor.alternatives.push_back(value);
    }
    factors.push_back(factor);
  }

  std::vector<std::vector<Assignment>> methods;
  std::vector<Assignment> baseline;
  for (const Factor& factor : factors) baseline.push_back({factor.key, factor.baseline});
  methods.push_back(baseline);
  for (std::size_t f = 0; f < factors.size(); ++f) {
    for (const std::string& alternative : factors[f].alternatives) {
      std::vector<Assignment> method = baseline;
      method[f].value = alternative;
      methods.push_back(method);
    }
  }

  Design design{"one-factor-at-a-time", {std::string(kStepKey)}, {}};
  for (const Factor& factor : factors) design.keys.push_back(factor.key);
  for (const auto& method : methods) {
    for (const std::string& step : steps) {
      Configuration configuration{{{std::string(kStepKey), step}}};
      configuration.assignments.insert(configuration.assignments.end(), method.begin(), method.end());
      design.configurations.push_back(std::move(configuration));
    }
  }
  return design;
}

nlohmann::json assignmentValue(const Assignment& assignment) {
  try {
    return nlohmann::json::parse(assignment.value);
  } catch (const nlohmann::json::parse_error&) {
    return assignment.value;  // a bare word is a string, as with --set
  }
}

std::string describeAssignment(const Assignment& assignment) {
  const nlohmann::json value = assignmentValue(assignment);
  const auto onOff = [&](const std::string& name) { return name + (value.get<bool>() ? " on" : " off"); };
  if (assignment.key == "interpolation" && value.is_string()) return value.get<std::string>();
  if (assignment.key == "classification" && value.is_string()) {
    return value.get<std::string>() == "preintegrated" ? "pre-integration"
                                                       : value.get<std::string>() + "-classification";
  }
  if (assignment.key == "empty_space_skipping" && value.is_boolean()) return onOff("skipping");
  if (assignment.key == "early_termination") {
    if (value.is_boolean()) return onOff("early termination");
    return "early termination " + assignment.value;
  }
  if (assignment.key == "mode" && value.is_string()) return value.get<std::string>();
  if (value.is_boolean()) return onOff(assignment.key);
  return assignment.key + "=" + assignment.value;
}

std::string methodLabel(const Configuration& configuration) {
  std::string label;
  for (const auto& assignment : configuration.assignments) {
    if (assignment.key == kStepKey) continue;
    label += (label.empty() ? "" : ", ") + describeAssignment(assignment);
  }
  return label.empty() ? "scene settings" : label;
}

}  // namespace voltra::app
