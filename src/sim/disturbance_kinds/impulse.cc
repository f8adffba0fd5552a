// `impulse`: an impulse [N·s] at a point of a link, delivered as impulse/dt over the one physics
// step that contains `time` (telemetry: the norm of that force, N).
#include "src/sim/builtin_disturbances.h"
#include "src/sim/disturbance_kinds/point_on_link.h"

namespace cartpole {
namespace {

class Impulse final : public AppliedDisturbance {
 public:
  Impulse(PointOnLink p, int link, double time) : p_(std::move(p)), link_(link), time_(time) {}
  bool active(double t, double dt) const override { return t <= time_ + 1e-12 && time_ < t + dt - 1e-12; }
  double apply(double dt, PlantInput& input) const override {
    input.point_forces.push_back({link_, p_.vector / dt, p_.vector_frame, p_.point, p_.point_frame});
    return p_.vector.norm() / dt;
  }
  DisturbanceDrawing drawing() const override { return p_.drawing(link_); }

 private:
  PointOnLink p_;
  int link_;
  double time_;
};

class ImpulseRecipe final : public DisturbanceRecipe {
 public:
  ImpulseRecipe(PointOnLink p, double time) : p_(std::move(p)), time_(time) {}
  std::unique_ptr<AppliedDisturbance> bind(const DisturbanceBinding& b, const Schedule&) const override {
    return std::make_unique<Impulse>(p_, p_.link_index(b.model), time_);
  }

 private:
  PointOnLink p_;
  double time_;
};

const FieldTable<PointOnLink>& impulse_fields() {
  static const FieldTable<PointOnLink> table = PointOnLink::fields("impulse", "N*s", "the impulse");
  return table;
}

struct ImpulseTime {
  double time = 0.0;  // s
};

const FieldTable<ImpulseTime>& time_fields() {
  static const FieldTable<ImpulseTime> table({number_field("time", "s", &ImpulseTime::time, "when it is delivered",
                                                           {.domain = Domain::non_negative}, Presence::required)});
  return table;
}

}  // namespace

DisturbanceKind impulse_disturbance() {
  DisturbanceKind kind{
      .name = "impulse",
      .description = "impulse at a point of a link, delivered over the one step containing its time",
      .unit = "N",
      .fields = impulse_fields().infos(),
      .scheduled = false,
      .read = [](FieldSource& entry) -> std::shared_ptr<const DisturbanceRecipe> {
        PointOnLink p = impulse_fields().read(entry);
        return std::make_shared<ImpulseRecipe>(std::move(p), time_fields().read(entry).time);
      }};
  for (const FieldInfo& field : time_fields().infos()) kind.fields.push_back(field);
  return kind;
}

}  // namespace cartpole
