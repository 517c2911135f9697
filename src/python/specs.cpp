#include "specs.hpp"

#include <pybind11/stl.h>

#include "hoplab/lua/binding.hpp"
#include "hoplab/lua/spec.hpp"

namespace hoplab::python {
namespace {

const char* type_name(lua::ParamType type) {
  switch (type) {
    case lua::ParamType::number:
      return "number";
    case lua::ParamType::integer:
      return "integer";
    case lua::ParamType::boolean:
      return "boolean";
    case lua::ParamType::string:
      return "string";
    case lua::ParamType::choice:
      return "choice";
    case lua::ParamType::numbers:
      return "numbers";
    case lua::ParamType::strings:
      return "strings";
    case lua::ParamType::table:
      return "table";
    case lua::ParamType::value:
      return "value";
  }
  return "value";
}

py::list fields_list(const std::vector<lua::Field>* fields) {
  py::list list;
  if (!fields) return list;
  for (const lua::Field& field : *fields)
    list.append(py::dict(py::arg("name") = field.name, py::arg("unit") = field.unit,
                         py::arg("doc") = field.doc));
  return list;
}

py::list params_list(const std::vector<lua::Param>& params) {
  py::list list;
  for (const lua::Param& param : params) {
    py::dict entry(py::arg("name") = param.name, py::arg("type") = type_name(param.type),
                   py::arg("unit") = param.unit, py::arg("default") = param.fallback,
                   py::arg("required") = param.required(), py::arg("doc") = param.doc,
                   py::arg("rule") = param.rule.text(), py::arg("choices") = param.choices,
                   py::arg("type_text") = param.type_text, py::arg("count") = param.count);
    entry["number_default"] =
        param.number_default ? py::object(py::float_(*param.number_default)) : py::none();
    entry["fields"] = param.fields ? params_list(*param.fields) : py::list();
    list.append(entry);
  }
  return list;
}

py::dict spec_dict(const std::string& name, const lua::FunctionSpec& spec) {
  return py::dict(
      py::arg("name") = name, py::arg("spec_name") = spec.name, py::arg("summary") = spec.summary,
      py::arg("shape") = spec.shape == lua::CallShape::options ? "options" : "positional",
      py::arg("returns") = spec.returns, py::arg("params") = params_list(spec.params),
      py::arg("fields") = fields_list(spec.fields), py::arg("columns") = fields_list(spec.columns),
      py::arg("example") = spec.example);
}

}  // namespace

py::list function_specs(Session& session) {
  return session.read([](lua_State* L) {
    py::list list;
    for (const lua::Registered& function : lua::registered_functions(L))
      if (function.spec) list.append(spec_dict(function.name, *function.spec));
    return list;
  });
}

py::list class_specs(Session& session) {
  return session.read([](lua_State* L) {
    py::list list;
    for (const lua::RegisteredClass& c : lua::registered_classes(L)) {
      py::list methods;
      for (const lua::Registered& method : c.methods)
        if (method.spec) methods.append(method.name);
      list.append(py::dict(py::arg("name") = c.spec->name, py::arg("summary") = c.spec->summary,
                           py::arg("methods") = methods));
    }
    return list;
  });
}

}  // namespace hoplab::python
