// `cart_force`: a force [N] along the cart's axis on the disturbance channel (not the actuator:
// the actuator's limits do not apply to it and telemetry keeps it apart from force_applied).
#include "src/sim/builtin_disturbances.h"
#include "src/sim/disturbance_kinds/constant_input.h"

namespace cartpole {
namespace {

class CartForceRecipe final : public DisturbanceRecipe {
 public:
  explicit CartForceRecipe(double force) : force_(force) {}
  std::unique_ptr<AppliedDisturbance> bind(const DisturbanceBinding& b, const Schedule& schedule) const override {
    const PointForce force{b.model.cart_link, b.e_W * force_, Frame::world, Eigen::Vector3d::Zero(), Frame::link};
    DisturbanceDrawing drawing;
    drawing.anchor = DisturbanceDrawing::Anchor::cart_axis;
    return std::make_unique<ConstantInput>(schedule, std::nullopt, force, force_, drawing);
  }

 private:
  double force_;
};

struct CartForceSettings {
  double force = 0.0;
};

const FieldTable<CartForceSettings>& cart_force_fields() {
  static const FieldTable<CartForceSettings> table(
      {number_field("force", "N", &CartForceSettings::force, "force along the cart's +x", {}, Presence::required)});
  return table;
}

}  // namespace

DisturbanceKind cart_force_disturbance() {
  DisturbanceKind kind{
      .name = "cart_force",
      .description = "force along the cart axis, on the disturbance channel (not the actuator)",
      .unit = "N",
      .fields = cart_force_fields().infos(),
      .read = [](FieldSource& entry) -> std::shared_ptr<const DisturbanceRecipe> {
        return std::make_shared<CartForceRecipe>(cart_force_fields().read(entry).force);
      }};
  return kind;
}

}  // namespace cartpole
