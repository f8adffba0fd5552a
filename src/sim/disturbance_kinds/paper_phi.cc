// `paper_phi`: the paper's φ [rad/s²], the disturbance term of θ̈ = f + g·u + φ (eq. 4), applied as
// the pole torque that gives exactly θ̈ = φ at θ = 0 on this model (τ = φ / (M⁻¹)₂₂).
#include "src/sim/builtin_disturbances.h"
#include "src/sim/disturbance_kinds/constant_input.h"

namespace cartpole {
namespace {

class PaperPhiRecipe final : public DisturbanceRecipe {
 public:
  explicit PaperPhiRecipe(double phi) : phi_(phi) {}
  std::unique_ptr<AppliedDisturbance> bind(const DisturbanceBinding& b, const Schedule& schedule) const override {
    const LinkTorque torque{b.model.pole_link, b.a_W * (phi_ * b.torque_per_unit_phi), Frame::world};
    return std::make_unique<ConstantInput>(schedule, torque, std::nullopt, phi_, DisturbanceDrawing{});
  }

 private:
  double phi_;
};

struct PaperPhiSettings {
  double phi = 0.0;
};

const FieldTable<PaperPhiSettings>& paper_phi_fields() {
  static const FieldTable<PaperPhiSettings> table(
      {number_field("phi", "rad/s^2", &PaperPhiSettings::phi, "angular acceleration it adds at theta = 0", {}, Presence::required)});
  return table;
}

}  // namespace

DisturbanceKind paper_phi_disturbance() {
  DisturbanceKind kind{
      .name = "paper_phi",
      .description = "the paper's phi in theta_ddot, as the equivalent pole torque at theta = 0",
      .unit = "rad/s^2",
      .fields = paper_phi_fields().infos(),
      .read = [](FieldSource& entry) -> std::shared_ptr<const DisturbanceRecipe> {
        return std::make_shared<PaperPhiRecipe>(paper_phi_fields().read(entry).phi);
      }};
  return kind;
}

}  // namespace cartpole
