#include "platoon_ros/parameters.hpp"

#include <ros/this_node.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "platoon/core/config_error.hpp"
#include "platoon_ros/conversions.hpp"

namespace platoon::rosmsg {

namespace {

// A parameter's value as YAML text, for the scenario reader's own strict parsing.
std::string yamlText(XmlRpc::XmlRpcValue& v, const std::string& name) {
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean: return static_cast<bool>(v) ? "true" : "false";
    case XmlRpc::XmlRpcValue::TypeInt: return std::to_string(static_cast<int>(v));
    case XmlRpc::XmlRpcValue::TypeDouble: {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.17g", static_cast<double>(v));
      return buf;
    }
    case XmlRpc::XmlRpcValue::TypeString: return static_cast<std::string>(v);
    case XmlRpc::XmlRpcValue::TypeArray: {
      std::string out = "[";
      for (int i = 0; i < v.size(); ++i) out += (i ? ", " : "") + yamlText(v[i], name);
      return out + "]";
    }
    default: throw ConfigError(name, "parameter of a type a scenario key cannot take");
  }
}

}  // namespace

std::vector<std::string> parameterOverrides(const ::ros::NodeHandle& pnh, const std::vector<std::string>& own) {
  std::vector<std::string> names;
  pnh.getParamNames(names);
  const std::string prefix = pnh.getNamespace() + "/";
  std::vector<std::string> overrides;
  for (const std::string& full : names) {
    if (full.compare(0, prefix.size(), prefix) != 0) continue;
    std::string key = full.substr(prefix.size());
    if (std::find(own.begin(), own.end(), key) != own.end()) continue;
    XmlRpc::XmlRpcValue v;
    if (!pnh.getParam(key, v)) continue;
    if (key == "set") {
      if (v.getType() == XmlRpc::XmlRpcValue::TypeString) {
        overrides.push_back(static_cast<std::string>(v));
        continue;
      }
      if (v.getType() != XmlRpc::XmlRpcValue::TypeArray) throw ConfigError("~set", "must be a list of \"key=value\"");
      for (int i = 0; i < v.size(); ++i) {
        if (v[i].getType() != XmlRpc::XmlRpcValue::TypeString)
          throw ConfigError("~set", "must be a list of \"key=value\"");
        overrides.push_back(static_cast<std::string>(v[i]));
      }
      continue;
    }
    std::replace(key.begin(), key.end(), '/', '.');
    overrides.push_back(key + "=" + yamlText(v, "~" + full.substr(prefix.size())));
  }
  std::sort(overrides.begin(), overrides.end());
  return overrides;
}

Scenario loadScenarioFromParameters(const ::ros::NodeHandle& pnh, const std::vector<std::string>& own,
                                    const std::string& default_scenario, const std::vector<std::string>& extra) {
  std::string path;
  pnh.param<std::string>("scenario", path, default_scenario);
  std::vector<std::string> overrides = parameterOverrides(pnh, own);
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  return loadScenario(path, overrides);
}

std::size_t vehicleIndex(const ::ros::NodeHandle& pnh) {
  int index = 0;
  if (pnh.getParam("index", index)) {
    if (index < 1) throw ConfigError("~index", "must be >= 1 (the leader is 0; got " + std::to_string(index) + ")");
    return static_cast<std::size_t>(index);
  }
  // The vehicle's namespace: /robot3/platoon_follower is vehicle 3.
  const std::string ns = ::ros::this_node::getNamespace();
  const std::optional<std::size_t> i = robotIndexOf(ns);
  if (i && *i >= 1) return *i;
  throw ConfigError("~index", "not set, and the namespace '" + ns + "' is not /robotN (N >= 1)");
}

double percentile(std::vector<double>& values, double p) {
  if (values.empty()) return 0.0;
  const auto rank = static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(values.size())));
  const std::size_t k = rank == 0 ? 0 : rank - 1;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

}  // namespace platoon::rosmsg
