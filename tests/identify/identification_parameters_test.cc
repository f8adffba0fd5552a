#include "src/identify/identification_parameters.h"

#include <gtest/gtest.h>

#include "cartpole/core/error.h"
#include "src/model/cart_pole_geometry.h"
#include "cartpole/model/urdf_loader.h"

namespace cartpole::identify {
namespace {

TEST(IdentificationParameters, ReadsTheModelsOwnValues) {
  const ModelDescription model = load_model("models/cartpole.urdf");
  const ParameterValues v = model_parameter_values(model);
  EXPECT_EQ(at(v, ParameterKey::cart_mass), 0.5);
  EXPECT_EQ(at(v, ParameterKey::pole_mass), 0.2);
  EXPECT_EQ(at(v, ParameterKey::pole_com), 0.5);
  EXPECT_NEAR(at(v, ParameterKey::pole_inertia), 0.2 / 12.0, 1e-15);
  EXPECT_EQ(at(v, ParameterKey::cart_damping), 0.0);
  EXPECT_EQ(at(v, ParameterKey::actuator_gain), 1.0);
  EXPECT_EQ(at(v, ParameterKey::sensor_theta_offset), 0.0);
}

TEST(IdentificationParameters, ModelWithAppliesEveryValueThroughModelOverrides) {
  const ModelDescription base = load_model("models/cartpole.urdf");
  ParameterValues v = model_parameter_values(base);
  at(v, ParameterKey::cart_mass) = 0.7;
  at(v, ParameterKey::pole_mass) = 0.25;
  at(v, ParameterKey::pole_com) = 0.45;
  at(v, ParameterKey::pole_inertia) = 0.012;
  at(v, ParameterKey::cart_damping) = 0.4;
  at(v, ParameterKey::pole_friction) = 0.001;
  const ModelDescription model = model_with(base, v);
  // Read back, the model has exactly the values asked for.
  const ParameterValues back = model_parameter_values(model);
  for (ParameterKey key : {ParameterKey::cart_mass, ParameterKey::pole_mass, ParameterKey::pole_com, ParameterKey::pole_inertia,
                           ParameterKey::cart_damping, ParameterKey::pole_friction}) {
    EXPECT_NEAR(at(back, key), at(v, key), 1e-15) << info(key).name;
  }
  const CartPoleGeometry g = geometry_from_model(model);
  EXPECT_NEAR(g.pole_inertia_about_axis_at_com(), 0.012, 1e-15);
  EXPECT_NEAR(g.com_distance_from_axis(), 0.45, 1e-15);
  EXPECT_NEAR(g.cart_mass, 0.7, 1e-15);
}

TEST(IdentificationParameters, OverridesForNamesTheModelsLinksAndJoints) {
  const ModelDescription base = load_model("models/cartpole.urdf");
  ParameterValues v = model_parameter_values(base);
  at(v, ParameterKey::cart_friction) = 0.1;
  const ModelOverrides o = overrides_for(base, v, {ParameterKey::cart_friction});
  ASSERT_EQ(o.joints.size(), 1u);
  EXPECT_EQ(o.joints[0].joint, "cart_slide");
  EXPECT_EQ(o.joints[0].friction, 0.1);
  EXPECT_TRUE(o.links.empty());
}

TEST(IdentificationParameters, UnknownKeyIsAnErrorWithTheKeys) {
  try {
    parameter_key("pole.mas", "--fit pole.mas");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "--fit pole.mas: unknown parameter 'pole.mas' (did you mean 'pole.mass'?); the parameters are cart.mass, "
                 "pole.mass, pole.com, pole.inertia, cart.damping, pole.damping, cart.friction, pole.friction, actuator.gain, "
                 "sensor.theta_offset, input.delay");
  }
}

}  // namespace
}  // namespace cartpole::identify
