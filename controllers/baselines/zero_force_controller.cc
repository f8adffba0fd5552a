#include "controllers/baselines/zero_force_controller.h"

#include <memory>

#include "cartpole/core/error.h"

namespace cartpole {
namespace {

class ZeroForceRecipe final : public ControllerRecipe {
 public:
  std::unique_ptr<Controller> make() const override { return std::make_unique<ZeroForceController>(); }
  std::vector<std::pair<std::string, std::string>> resolved_fields() const override { return {}; }
};

}  // namespace

const std::vector<std::string>& ZeroForceController::channel_names() const {
  static const std::vector<std::string> none;
  return none;
}

ControllerType zero_force_controller_type() {
  ControllerType type;
  type.name = "none";
  type.description = "no controller: zero cart force (open-loop runs)";
  type.configure = [](const std::vector<ControllerParameter>& parameters, const ControllerContext&)
      -> std::shared_ptr<const ControllerRecipe> {
    if (!parameters.empty()) throw Error(parameters.front().where + ": controller type 'none' takes no parameters");
    return std::make_shared<ZeroForceRecipe>();
  };
  return type;
}

}  // namespace cartpole
