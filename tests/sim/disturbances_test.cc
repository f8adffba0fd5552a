#include "src/sim/disturbances.h"

#include <gtest/gtest.h>

#include <set>

#include "cartpole/model/urdf_loader.h"
#include "src/plant/analytic_plant.h"

namespace cartpole {
namespace {

const Eigen::Vector3d kGravity(0, 0, -9.8);

// One disturbance entry from YAML text, through the registry (as a scenario reads it).
DisturbanceSpec entry(const std::string& yaml) { return parse_disturbance(yaml, "test.yaml", 20.0); }

std::string error_of(const std::string& yaml) {
  try {
    entry(yaml);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Disturbances, PaperPhiIsTheEquivalentPoleTorqueAtUpright) {
  const ModelDescription model = load_model("models/cartpole.urdf");
  const Disturbances d({entry("{kind: paper_phi, phi: 10, windows: [[2.5, 7.5]]}")}, model, kGravity);
  // docs/controller.md: tau = phi m l^2 (4/3 - m/(M+m)) = phi / 19.09 N*m on Table 1.
  EXPECT_NEAR(d.torque_per_unit_phi(), 0.2 * 0.25 * (4.0 / 3.0 - 0.2 / 0.7), 1e-12);
  PlantInput input;
  std::vector<double> magnitudes;
  d.apply(3.0, 1e-3, input, magnitudes);
  ASSERT_EQ(input.link_torques.size(), 1u);
  // The torque produces exactly phi in theta_ddot at theta = 0 (no other input).
  AnalyticPlant plant(model, AnalyticPlantConfig{1e-3, Eigen::Vector3d::Zero()});
  EXPECT_NEAR(plant.accelerations(JointState{}, input)[1], 10.0, 1e-12);
  EXPECT_EQ(magnitudes, std::vector<double>{10.0});
  PlantInput off;
  d.apply(7.5, 1e-3, off, magnitudes);  // windows are half-open
  EXPECT_TRUE(off.link_torques.empty());
  EXPECT_EQ(magnitudes, std::vector<double>{0.0});
  EXPECT_EQ(d.column_names(), std::vector<std::string>{"dist_paper_phi0 [rad/s^2]"});
}

TEST(Disturbances, ImpulseIsDeliveredOverOneStep) {
  const ModelDescription model = load_model("models/cartpole.urdf");
  const Disturbances d({entry("{kind: impulse, link: pole, point: [0, 0, 1], impulse: [0.05, 0, 0], time: 1.0005}")},
                       model, kGravity);
  std::vector<double> magnitudes;
  int steps_on = 0;
  double delivered = 0;
  for (int k = 0; k < 2000; ++k) {
    PlantInput input;
    d.apply(k * 1e-3, 1e-3, input, magnitudes);
    for (const PointForce& f : input.point_forces) {
      ++steps_on;
      delivered += f.force.x() * 1e-3;
      EXPECT_EQ(f.link, model.pole_link);
    }
  }
  EXPECT_EQ(steps_on, 1);
  EXPECT_NEAR(delivered, 0.05, 1e-15);
  EXPECT_EQ(d.drawings()[0].anchor, DisturbanceDrawing::Anchor::link_point);
}

TEST(Disturbances, CartForceUsesTheDisturbanceChannel) {
  const ModelDescription model = load_model("models/cartpole.urdf");
  const Disturbances d({entry("{kind: cart_force, force: 2, always: true}")}, model, kGravity);
  PlantInput input;
  std::vector<double> magnitudes;
  d.apply(0.0, 1e-3, input, magnitudes);
  EXPECT_EQ(input.cart_force, 0.0);  // actuation untouched
  ASSERT_EQ(input.point_forces.size(), 1u);
  EXPECT_EQ(input.point_forces[0].link, model.cart_link);
  EXPECT_DOUBLE_EQ(input.point_forces[0].force.x(), 2.0);
}

TEST(Disturbances, AnUnknownLinkNamesTheKeyAndTheModelsLinks) {
  const ModelDescription model = load_model("models/cartpole.urdf");
  try {
    Disturbances({entry("{kind: force_at_point, link: pol, force: [1, 0, 0], always: true}")}, model, kGravity);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("disturbances[0].link: link 'pol' is not in models/cartpole.urdf (did you mean 'pole'?)"),
              std::string::npos) << m;
  }
}

TEST(Disturbances, AnUnknownKindListsTheRegisteredOnes) {
  const std::string m = error_of("{kind: pole_torq, torque: 1, always: true}");
  EXPECT_NE(m.find("disturbances[0].kind: expected one of pole_torque | paper_phi"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'pole_torque'"), std::string::npos) << m;
}

// The registry's field table is what the kind reads: every key it resolves is listed, and every
// listed field is read (no field documented but ignored, none read but undocumented).
TEST(DisturbanceRegistry, FieldTablesMatchWhatEachKindReads) {
  const std::map<std::string, std::string> examples = {
      {"pole_torque", "{kind: pole_torque, torque: 1, always: true}"},
      {"paper_phi", "{kind: paper_phi, phi: 1, always: true}"},
      {"cart_force", "{kind: cart_force, force: 1, always: true}"},
      {"force_at_point", "{kind: force_at_point, link: pole, force: [1, 0, 0], always: true}"},
      {"impulse", "{kind: impulse, link: pole, impulse: [1, 0, 0], time: 1}"},
  };
  ASSERT_EQ(disturbance_registry().names().size(), examples.size()) << "add an example for the new kind";
  for (const DisturbanceKind& kind : disturbance_registry().entries()) {
    auto source = std::make_shared<YamlSource>();
    source->file = "test.yaml";
    YAML::Node resolved(YAML::NodeType::Map);
    read_disturbance(YamlReader(YAML::Load(examples.at(kind.name)), "d", source, resolved), 0, 10.0);
    std::set<std::string> read;
    for (const auto& item : resolved) read.insert(item.first.Scalar());
    for (const char* generic : {"kind", "label", "always"}) read.erase(generic);
    std::set<std::string> listed;
    for (const FieldInfo& f : kind.fields) listed.insert(f.name);
    EXPECT_EQ(read, listed) << kind.name;
    // ... and a default the table states is the default the reader applies.
    for (const FieldInfo& f : kind.fields) {
      if (!f.default_text) continue;
      const YAML::Node stated = YAML::Load(*f.default_text), applied = resolved[f.name];
      ASSERT_EQ(stated.IsSequence(), applied.IsSequence()) << kind.name << "." << f.name;
      if (stated.IsSequence()) {
        ASSERT_EQ(stated.size(), applied.size()) << kind.name << "." << f.name;
        for (size_t i = 0; i < stated.size(); ++i) {
          EXPECT_EQ(stated[i].as<double>(), applied[i].as<double>()) << kind.name << "." << f.name;
        }
      } else {
        EXPECT_EQ(stated.Scalar(), applied.Scalar()) << kind.name << "." << f.name;
      }
    }
  }
}

}  // namespace
}  // namespace cartpole
