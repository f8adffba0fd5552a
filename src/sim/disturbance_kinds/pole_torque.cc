// `pole_torque`: a pure torque [N·m] about the pole axis (+ tilts the pole toward +theta).
#include "src/sim/builtin_disturbances.h"
#include "src/sim/disturbance_kinds/constant_input.h"

namespace cartpole {
namespace {

class PoleTorqueRecipe final : public DisturbanceRecipe {
 public:
  explicit PoleTorqueRecipe(double torque) : torque_(torque) {}
  std::unique_ptr<AppliedDisturbance> bind(const DisturbanceBinding& b, const Schedule& schedule) const override {
    return std::make_unique<ConstantInput>(schedule, LinkTorque{b.model.pole_link, b.a_W * torque_, Frame::world},
                                           std::nullopt, torque_, DisturbanceDrawing{});
  }

 private:
  double torque_;
};

struct PoleTorqueSettings {
  double torque = 0.0;
};

const FieldTable<PoleTorqueSettings>& pole_torque_fields() {
  static const FieldTable<PoleTorqueSettings> table(
      {number_field("torque", "N*m", &PoleTorqueSettings::torque, "torque about the pole axis", {}, Presence::required)});
  return table;
}

}  // namespace

DisturbanceKind pole_torque_disturbance() {
  DisturbanceKind kind{
      .name = "pole_torque",
      .description = "pure torque about the pole axis (+ tilts the pole toward +theta)",
      .unit = "N*m",
      .fields = pole_torque_fields().infos(),
      .read = [](FieldSource& entry) -> std::shared_ptr<const DisturbanceRecipe> {
        return std::make_shared<PoleTorqueRecipe>(pole_torque_fields().read(entry).torque);
      }};
  return kind;
}

}  // namespace cartpole
