#include "cartpole/controllers/controller_registry.h"

#include "cartpole/core/did_you_mean.h"
#include "cartpole/core/error.h"
#include "controllers/builtin_controllers.h"

namespace cartpole {
namespace {

bool is_snake_case(const std::string& name) {
  if (name.empty() || !(name[0] >= 'a' && name[0] <= 'z')) return false;
  for (char c : name) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  }
  return true;
}

}  // namespace

void ControllerRegistry::add(ControllerType type) {
  if (!is_snake_case(type.name)) {
    throw Error("controller registry: type name must be snake_case ASCII (a-z, 0-9, _), got '" + type.name + "'");
  }
  if (find(type.name) != nullptr) {
    throw Error("controller registry: a controller type named '" + type.name + "' is already registered");
  }
  if (!type.configure) throw Error("controller registry: type '" + type.name + "' has no configure function");
  types_.push_back(std::move(type));
}

const ControllerType* ControllerRegistry::find(const std::string& name) const {
  for (const ControllerType& type : types_) {
    if (type.name == name) return &type;
  }
  return nullptr;
}

const ControllerType& ControllerRegistry::get(const std::string& name, const std::string& where) const {
  if (const ControllerType* type = find(name)) return *type;
  std::string known;
  for (const std::string& n : names()) known += (known.empty() ? "" : ", ") + n;
  throw Error(where + ": unknown controller type '" + name + "'" + did_you_mean(name, names()) +
              "; registered: " + known);
}

std::vector<std::string> ControllerRegistry::names() const {
  std::vector<std::string> out;
  for (const ControllerType& type : types_) out.push_back(type.name);
  return out;
}

ControllerRegistry& controller_registry() {
  static ControllerRegistry registry = [] {
    ControllerRegistry r;
    register_builtin_controllers(r);
    return r;
  }();
  return registry;
}

}  // namespace cartpole
