// `force_at_point`: a force [N] at a point of any link, each in the link or the world frame.
#include "src/sim/builtin_disturbances.h"
#include "src/sim/disturbance_kinds/constant_input.h"
#include "src/sim/disturbance_kinds/point_on_link.h"

namespace cartpole {
namespace {

class ForceAtPointRecipe final : public DisturbanceRecipe {
 public:
  explicit ForceAtPointRecipe(PointOnLink p) : p_(std::move(p)) {}
  std::unique_ptr<AppliedDisturbance> bind(const DisturbanceBinding& b, const Schedule& schedule) const override {
    const int link = p_.link_index(b.model);
    const PointForce force{link, p_.vector, p_.vector_frame, p_.point, p_.point_frame};
    return std::make_unique<ConstantInput>(schedule, std::nullopt, force, p_.vector.norm(), p_.drawing(link));
  }

 private:
  PointOnLink p_;
};

const FieldTable<PointOnLink>& force_fields() {
  static const FieldTable<PointOnLink> table = PointOnLink::fields("force", "N", "the force");
  return table;
}

}  // namespace

DisturbanceKind force_at_point_disturbance() {
  DisturbanceKind kind{
      .name = "force_at_point",
      .description = "force at a point of a link (telemetry: its norm)",
      .unit = "N",
      .fields = force_fields().infos(),
      .read = [](FieldSource& entry) -> std::shared_ptr<const DisturbanceRecipe> {
        return std::make_shared<ForceAtPointRecipe>(force_fields().read(entry));
      }};
  return kind;
}

}  // namespace cartpole
