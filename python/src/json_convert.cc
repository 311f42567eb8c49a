// nlohmann JSON <-> Python objects, both ways, for the library's JSON forms of results, plans and
// contact sets.
#include "python/src/bindings.h"

#include <cmath>

namespace graspsim::python {

namespace {

template <typename Json>
py::object convert(const Json& j) {
  using value_t = nlohmann::json::value_t;
  switch (j.type()) {
    case value_t::null: return py::none();
    case value_t::boolean: return py::bool_(j.template get<bool>());
    case value_t::number_integer: return py::int_(j.template get<long long>());
    case value_t::number_unsigned: return py::int_(j.template get<unsigned long long>());
    case value_t::number_float: return py::float_(j.template get<double>());
    case value_t::string: return py::str(j.template get_ref<const std::string&>());
    case value_t::array: {
      py::list out;
      for (const auto& item : j) out.append(convert(item));
      return std::move(out);
    }
    case value_t::object: {
      py::dict out;
      for (const auto& [key, value] : j.items()) out[py::str(key)] = convert(value);
      return std::move(out);
    }
    default: return py::none();  // binary and discarded values do not occur in our files
  }
}

}  // namespace

py::object toPython(const nlohmann::json& j) { return convert(j); }
py::object toPython(const nlohmann::ordered_json& j) { return convert(j); }

nlohmann::json fromPython(const py::handle& o) {
  if (o.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(o)) return o.cast<bool>();
  if (py::isinstance<py::int_>(o)) return o.cast<long long>();
  if (py::isinstance<py::float_>(o)) return o.cast<double>();
  if (py::isinstance<py::str>(o)) return o.cast<std::string>();
  if (py::isinstance<py::dict>(o)) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [key, value] : o.cast<py::dict>()) out[py::str(key).cast<std::string>()] = fromPython(value);
    return out;
  }
  if (py::isinstance<py::sequence>(o)) {  // lists, tuples and 1-D numpy arrays
    nlohmann::json out = nlohmann::json::array();
    for (const auto& item : o.cast<py::sequence>()) out.push_back(fromPython(item));
    return out;
  }
  if (py::hasattr(o, "__index__")) return o.cast<long long>();  // numpy integers
  if (py::hasattr(o, "__float__")) return o.cast<double>();      // numpy floats
  throw py::type_error("cannot convert " + py::repr(o).cast<std::string>() + " to JSON");
}

}  // namespace graspsim::python
