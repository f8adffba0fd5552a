#include "python/src/python_controller_type.h"

#include <pybind11/pybind11.h>

#include <filesystem>
#include <memory>
#include <utility>

#include "python/src/python_controller.h"

namespace py = pybind11;

namespace cartpole {
namespace {

// A parameter's text as the Python value the constructor gets: bool, int, float, else str.
py::object python_value(const std::string& text) {
  if (text == "true" || text == "True") return py::bool_(true);
  if (text == "false" || text == "False") return py::bool_(false);
  try {
    size_t used = 0;
    const long long integer = std::stoll(text, &used);
    if (used == text.size()) return py::int_(integer);
  } catch (const std::exception&) {
  }
  try {
    size_t used = 0;
    const double real = std::stod(text, &used);
    if (used == text.size()) return py::float_(real);
  } catch (const std::exception&) {
  }
  return py::str(text);
}

class PythonControllerRecipe final : public ControllerRecipe {
 public:
  PythonControllerRecipe(py::object cls, py::dict arguments, std::vector<std::pair<std::string, std::string>> fields,
                         std::string class_where, std::vector<std::string> files)
      : class_(std::move(cls)), arguments_(std::move(arguments)), fields_(std::move(fields)),
        class_where_(std::move(class_where)), files_(std::move(files)) {}

  ~PythonControllerRecipe() override {
    const py::gil_scoped_acquire gil;
    class_ = py::object();
    arguments_ = py::object();  // (an empty py::dict would still be an object to release)
  }

  std::unique_ptr<Controller> make() const override {
    const py::gil_scoped_acquire gil;
    py::object object;
    try {
      object = class_(**py::reinterpret_borrow<py::dict>(arguments_));
    } catch (const py::error_already_set& error) {
      throw Error(class_where_ + ": " + std::string(py::str(class_.attr("__name__"))) + "(" +
                  std::string(py::str(py::repr(arguments_))) + ") raised an exception:\n" + python_traceback(error));
    }
    return std::make_unique<PythonController>(std::move(object), class_where_);
  }
  std::vector<std::pair<std::string, std::string>> resolved_fields() const override { return fields_; }
  std::vector<std::string> input_files() const override { return files_; }

 private:
  py::object class_;
  py::object arguments_;  // a dict of the constructor's keyword arguments
  std::vector<std::pair<std::string, std::string>> fields_;
  std::string class_where_;
  std::vector<std::string> files_;
};

const Parameter& required(const std::vector<ControllerParameter>& parameters, const std::string& name,
                          const ControllerContext& context, const std::string& what) {
  const Parameter* p = find_parameter(parameters, name);
  if (p == nullptr || p->text.empty()) {
    throw Error(context.scenario_file + ": controller." + name + ": missing; controller type 'python' needs " + what);
  }
  return *p;
}

}  // namespace

ControllerType python_controller_type(std::function<void()> start_interpreter) {
  ControllerType type;
  type.name = "python";
  type.description = "a controller written in Python: a class with reset() and update(sensed) -> force (docs/python.md)";
  type.fields.push_back({"module", "", std::nullopt,
                         "the Python module defining the class, imported from the scenario file's directory first, then "
                         "sys.path"});
  type.fields.push_back({"class", "", std::nullopt,
                         "the controller class; every other key is passed to its constructor as a keyword argument "
                         "(true/false as bool, numbers as int or float, anything else as str)"});
  type.configure = [start = std::move(start_interpreter)](const std::vector<ControllerParameter>& parameters,
                                                          const ControllerContext& context)
      -> std::shared_ptr<const ControllerRecipe> {
    const Parameter& module = required(parameters, "module", context, "the Python module that defines the controller class");
    const Parameter& class_name = required(parameters, "class", context, "the name of the controller class in controller.module");
    if (start) start();
    const py::gil_scoped_acquire gil;
    py::object imported;
    try {
      py::list path = py::module_::import("sys").attr("path");
      const py::str directory(context.scenario_directory);
      if (!path.contains(directory)) path.insert(0, directory);
      imported = py::module_::import("importlib").attr("import_module")(module.text);
    } catch (py::error_already_set& error) {
      if (error.matches(PyExc_ModuleNotFoundError)) {
        throw Error(module.where + ": no Python module '" + module.text + "' in " + context.scenario_directory +
                    " (the scenario file's directory) or on sys.path (" + std::string(py::str(error.value())) + ")");
      }
      throw Error(module.where + ": importing Python module '" + module.text + "' raised an exception:\n" +
                  python_traceback(error));
    }
    const std::string module_file = py::hasattr(imported, "__file__") && !imported.attr("__file__").is_none()
                                        ? std::filesystem::absolute(py::str(imported.attr("__file__")).cast<std::string>()).string()
                                        : std::string();
    const std::string module_label = "module '" + module.text + "'" + (module_file.empty() ? "" : " (" + module_file + ")");
    if (!py::hasattr(imported, class_name.text.c_str())) {
      throw Error(class_name.where + ": " + module_label + " has no class '" + class_name.text + "'");
    }
    py::object cls = imported.attr(class_name.text.c_str());
    if (!PyType_Check(cls.ptr())) {
      throw Error(class_name.where + ": '" + class_name.text + "' in " + module_label + " is " +
                  std::string(py::str(py::type::handle_of(cls).attr("__name__"))) + ", not a class");
    }
    py::dict arguments;
    std::vector<std::pair<std::string, std::string>> fields = {{"module", module.text}, {"class", class_name.text}};
    for (const Parameter& p : parameters) {
      if (p.name == "module" || p.name == "class") continue;
      arguments[py::str(p.name)] = python_value(p.text);
      fields.emplace_back(p.name, p.text);
    }
    std::vector<std::string> files;
    if (!module_file.empty()) files.push_back(module_file);
    auto recipe = std::make_shared<PythonControllerRecipe>(cls, arguments, fields, class_name.where, files);
    // Built once now, so a constructor that raises or a missing method is a load error, not a run's.
    recipe->make();
    return recipe;
  };
  return type;
}

}  // namespace cartpole
