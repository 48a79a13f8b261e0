#include "python_config.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <string_view>

#include "mthrl/config/composer.hpp"
#include "mthrl/config/error.hpp"
#include "mthrl/config/schema.hpp"
#include "mthrl/config/yaml_tree.hpp"
#include "mthrl/plugin.hpp"

namespace py = pybind11;

namespace mthrl_python {
namespace {

// No file, no line: error messages then read "env.lanes: ...".
const mthrl::SourceLocation kNowhere{"", 0, 0};

// The descriptor the schema checks against: the plugin's own key table, under the plugin's
// kind and name so that messages name "env plugin 'highway'" as the host does.
const mthrl::PluginDescriptor& highway_descriptor() {
  static const mthrl::PluginDescriptor descriptor = [] {
    mthrl::PluginDescriptor d;
    d.kind = mthrl::PluginKind::kEnv;
    d.name = "highway";
    d.keys = highway::highway_keys().specs();
    return d;
  }();
  return descriptor;
}

// A float as YAML text that strtod reads back to the same double: Python's repr (shortest
// round trip, and "3.0" stays a float, as in YAML); infinities in YAML spelling; NaN as "nan",
// which the schema rejects as it rejects a NaN written in YAML.
std::string real_text(py::handle value) {
  const double x = value.cast<double>();
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  if (std::isnan(x)) return "nan";
  return py::repr(py::float_(x)).cast<std::string>();
}

// Python values -> the tree the YAML parser would have built: scalars keep their text (a str is
// a quoted scalar, so "3" stays a string, as `"3"` in YAML), lists become sequences, dicts maps.
// Nesting is capped as the YAML parser caps it (a dict that contains itself would not end).
mthrl::ConfigNode to_node(py::handle value, const std::string& path, int depth = 0) {
  if (depth > mthrl::kMaxYamlDepth) {
    throw mthrl::ConfigError(kNowhere, path,
                             fmt::format("nested deeper than {} levels", mthrl::kMaxYamlDepth));
  }
  if (value.is_none()) return mthrl::ConfigNode::null(kNowhere);
  if (py::isinstance<py::bool_>(value)) {
    return mthrl::ConfigNode::scalar(value.cast<bool>() ? "true" : "false", kNowhere);
  }
  // NumPy scalars too: numpy.bool_ is no Python bool, numpy.int64 no int (numpy.float64 is a
  // float), and sweeps over np.arange or np.linspace hand those out.
  if (std::string_view(Py_TYPE(value.ptr())->tp_name) == "numpy.bool_") {
    return mthrl::ConfigNode::scalar(PyObject_IsTrue(value.ptr()) ? "true" : "false", kNowhere);
  }
  if (py::isinstance<py::int_>(value) ||
      (PyIndex_Check(value.ptr()) && !py::isinstance<py::float_>(value))) {
    return mthrl::ConfigNode::scalar(
        py::str(py::int_(py::reinterpret_borrow<py::object>(value))).cast<std::string>(), kNowhere);
  }
  if (py::isinstance<py::float_>(value)) {
    return mthrl::ConfigNode::scalar(real_text(value), kNowhere);
  }
  if (py::isinstance<py::str>(value)) {
    return mthrl::ConfigNode::scalar(value.cast<std::string>(), kNowhere, true);
  }
  if (py::isinstance<py::dict>(value)) {
    mthrl::ConfigNode map = mthrl::ConfigNode::map(kNowhere);
    for (auto [key, item] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(key)) {
        throw mthrl::ConfigError(
            kNowhere, path,
            fmt::format("keys must be strings, got {}", py::repr(key).cast<std::string>()));
      }
      const std::string name = key.cast<std::string>();
      map.set(name, to_node(item, path + "." + name, depth + 1), kNowhere);
    }
    return map;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    mthrl::ConfigNode list = mthrl::ConfigNode::sequence(kNowhere);
    for (py::handle item : value) list.push_back(to_node(item, path, depth + 1));
    return list;
  }
  throw mthrl::ConfigError(
      kNowhere, path,
      fmt::format("expected a bool, int, float, str, list or dict, got {}",
                  py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>()));
}

highway::HighwayConfig from_section(const mthrl::ConfigNode& section) {
  if (const mthrl::ConfigNode* plugin = section.find("plugin")) {
    if (!plugin->is_scalar() || plugin->text() != "highway") {
      throw mthrl::ConfigError(plugin->where(), "env.plugin",
                               "this module runs the 'highway' env only");
    }
  }
  const mthrl::Settings settings = mthrl::validate_section(section, "env", highway_descriptor());
  return highway::read_highway_config(settings);
}

}  // namespace

highway::HighwayConfig highway_config_from_python(py::handle config) {
  if (!config.is_none() && !py::isinstance<py::dict>(config)) {
    throw mthrl::ConfigError(kNowhere, "env", "expected a dict of settings or None");
  }
  return from_section(to_node(config, "env"));
}

highway::HighwayConfig highway_config_from_yaml(const std::string& path) {
  const mthrl::ConfigNode root = mthrl::compose_config(path, {});
  const mthrl::ConfigNode* env = root.is_map() ? root.find("env") : nullptr;
  if (env == nullptr) {
    throw mthrl::ConfigError(root.where(), "env", "the file has no env: section");
  }
  return from_section(*env);
}

}  // namespace mthrl_python
