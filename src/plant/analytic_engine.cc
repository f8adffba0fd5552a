// The `analytic` engine: the closed-form Lagrange equations of the same model (AnalyticPlant),
// integrated with RK4. The reference the engine plant is checked against.
#include "src/core/number_format.h"
#include "src/plant/analytic_plant.h"
#include "src/plant/builtin_engines.h"

namespace cartpole {
namespace {

// The closed form has one integrator; the field is there so a scenario may state it.
enum class AnalyticIntegrator { rk4 };
struct AnalyticSettings {
  AnalyticIntegrator integrator = AnalyticIntegrator::rk4;
};

const FieldTable<AnalyticSettings>& analytic_settings_table() {
  static const FieldTable<AnalyticSettings> table({choice_field<AnalyticSettings, AnalyticIntegrator>(
      "integrator", &AnalyticSettings::integrator, {{"rk4", AnalyticIntegrator::rk4}},
      "the closed form always integrates with RK4")});
  return table;
}

class AnalyticRecipe final : public PlantRecipe {
 public:
  std::unique_ptr<Plant> make(const ModelDescription& model, const PlantSettings& settings) const override {
    AnalyticPlantConfig config;
    config.dt = settings.dt;
    config.gravity_W = settings.gravity_W;
    return std::make_unique<AnalyticPlant>(model, config);
  }
  std::string label() const override { return "analytic (rk4)"; }
  std::vector<std::pair<std::string, std::string>> resolved_fields() const override {
    return {{"integrator", "rk4"}};
  }
  std::vector<std::pair<std::string, std::string>> provenance() const override { return {}; }
  void print_audit(const ModelDescription&, const PlantSettings& settings, std::ostream& out) const override {
    out << "Closed-form plant: Lagrange's equations of the cart and pole above, RK4 at dt "
        << format_audit_number(settings.dt) << " s; no engine defaults; joint limits are not enforced (a run on a "
        << "finite track ends with track_limit; a scenario whose pole could reach its joint's stops is refused).\n";
  }
};

}  // namespace

PlantEngine analytic_engine() {
  PlantEngine engine;
  engine.name = "analytic";
  engine.enforces_joint_limits = false;
  engine.description = "closed-form Lagrange equations of the same model, RK4: the reference plant";
  engine.fields = analytic_settings_table().infos();
  engine.configure = [](FieldSource& source) -> std::shared_ptr<const PlantRecipe> {
    analytic_settings_table().read(source);
    return std::make_shared<AnalyticRecipe>();
  };
  return engine;
}

}  // namespace cartpole
