// The `bullet` engine: BulletPlant (btMultiBody, double precision) with the integrator chosen by
// `plant.integrator`. Its audit shows what Bullet is given (each moving link in its principal-axes
// COM frame, the joint-limit constraint of a finite rail) and every engine default it overrides.
#include <LinearMath/btScalar.h>

#include "src/core/number_format.h"
#include "src/plant/bullet_plant.h"
#include "src/plant/builtin_engines.h"
#include "src/plant/featherstone_layout.h"

namespace cartpole {
namespace {

struct BulletSettings {
  BulletIntegrator integrator = BulletIntegrator::rk4;
};

const FieldTable<BulletSettings>& bullet_settings_table() {
  static const FieldTable<BulletSettings> table({choice_field<BulletSettings, BulletIntegrator>(
      "integrator", &BulletSettings::integrator,
      {{"semi_implicit", BulletIntegrator::semi_implicit}, {"rk4", BulletIntegrator::rk4}},
      "semi_implicit: Bullet's default, first order; rk4: btMultiBody RK4 on the joint coordinates")});
  return table;
}

std::string vector3(const Eigen::Vector3d& v) {
  return format_audit_number(v.x()) + " " + format_audit_number(v.y()) + " " + format_audit_number(v.z());
}

class BulletRecipe final : public PlantRecipe {
 public:
  explicit BulletRecipe(BulletIntegrator integrator) : integrator_(integrator) {}

  std::unique_ptr<Plant> make(const ModelDescription& model, const PlantSettings& settings) const override {
    return std::make_unique<BulletPlant>(model, config(settings));
  }
  std::string label() const override { return "bullet (" + to_string(integrator_) + ")"; }
  std::vector<std::pair<std::string, std::string>> resolved_fields() const override {
    return {{"integrator", to_string(integrator_)}};
  }
  std::vector<std::pair<std::string, std::string>> provenance() const override {
    return {{"bullet_version", std::to_string(btGetVersion() / 100) + "." + std::to_string(btGetVersion() % 100)},
            {"bullet_precision", sizeof(btScalar) == sizeof(double) ? "double" : "single"}};
  }

  void print_audit(const ModelDescription& model, const PlantSettings& settings, std::ostream& out) const override {
    const FeatherstoneLayout layout = featherstone_layout(model);
    out << "Bullet multibody (double precision; link frames at the COM, principal axes):\n";
    const std::pair<const char*, const FeatherstoneLink*> links[] = {{"link 0 (cart)", &layout.cart},
                                                                     {"link 1 (pole)", &layout.pole}};
    for (const auto& [label, link] : links) {
      out << "  " << label << ": mass " << format_audit_number(link->mass) << " kg, principal inertia "
          << vector3(link->principal_inertia) << " kg·m², COM in link frame " << vector3(link->X_LB.translation())
          << " m, joint axis (body frame) " << vector3(link->joint_axis_B) << "\n";
    }
    if (layout.track_limits) {
      out << "  track limits enforced by a joint-limit constraint: " << format_audit_number(layout.track_limits->lower)
          << " .. " << format_audit_number(layout.track_limits->upper) << " m\n";
    } else {
      out << "  track: unbounded (limits at or beyond " << format_audit_number(kUnboundedJointLimit)
          << " m: no constraint)\n";
    }
    const BulletPlant plant(model, config(settings));
    out << "Engine defaults overridden (Bullet default -> value used; plant dt " << format_audit_number(settings.dt)
        << " s, " << to_string(integrator_) << "):\n";
    for (const EngineSetting& setting : plant.engine_settings()) {
      out << "  " << setting.name << ": " << setting.bullet_default << " -> " << setting.value_used << "  ("
          << setting.why << ")\n";
    }
  }

 private:
  BulletPlantConfig config(const PlantSettings& settings) const {
    BulletPlantConfig config;
    config.dt = settings.dt;
    config.gravity_W = settings.gravity_W;
    config.integrator = integrator_;
    return config;
  }

  BulletIntegrator integrator_;
};

}  // namespace

PlantEngine bullet_engine() {
  PlantEngine engine;
  engine.name = "bullet";
  engine.description = "Bullet btMultiBody (Featherstone), double precision: the true plant";
  engine.fields = bullet_settings_table().infos();
  engine.configure = [](FieldSource& source) -> std::shared_ptr<const PlantRecipe> {
    return std::make_shared<BulletRecipe>(bullet_settings_table().read(source).integrator);
  };
  return engine;
}

}  // namespace cartpole
