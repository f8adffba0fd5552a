// One frame of a known state, checked through the renderer's own projection: the pole's tip and
// the cart's centre land on pixels of their materials' colours, arrows appear where forces act,
// the HUD panel stands out from the background. Colour tests compare hues with margins, so
// rasterization and lighting details do not matter (no golden image).
#include "render/scene_renderer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "cartpole/core/error.h"
#include "src/model/cart_pole_geometry.h"
#include "cartpole/model/urdf_loader.h"

namespace cartpole {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

struct Rgb {
  int r, g, b;
};

class SceneRendererTest : public ::testing::Test {
 protected:
  SceneRendererTest() : model_(load_model("models/cartpole.urdf")) {
    settings_.width = 320;
    settings_.height = 240;
    settings_.distance = 2.0;
    state_.t = 1.25;
    state_.q.x = 3.7;       // off the origin: the follow camera must track it
    state_.q.theta = 0.3;   // leaning toward +x
  }

  Rgb pixel(const SceneRenderer& renderer, int column, int row_from_top) const {
    const int row = renderer.height() - 1 - row_from_top;  // the buffer is bottom row first
    const std::uint8_t* p = renderer.rgba() + 4 * (static_cast<size_t>(row) * renderer.width() + column);
    return {p[0], p[1], p[2]};
  }

  // True if any pixel within `radius` of where p_W projects satisfies `is_colour`.
  template <typename Predicate>
  bool near_projection(const SceneRenderer& renderer, const Eigen::Vector3d& p_W, int radius,
                       Predicate is_colour) const {
    const Eigen::Vector2d px = renderer.pixel_of(p_W, state_);
    for (int dr = -radius; dr <= radius; ++dr) {
      for (int dc = -radius; dc <= radius; ++dc) {
        const int c = static_cast<int>(std::lround(px.x())) + dc;
        const int r = static_cast<int>(std::lround(px.y())) + dr;
        if (c < 0 || r < 0 || c >= renderer.width() || r >= renderer.height()) continue;
        if (is_colour(pixel(renderer, c, r))) return true;
      }
    }
    return false;
  }

  ModelDescription model_;
  VideoSettings settings_;
  FrameState state_;
};

// pole_orange 0.93 0.52 0.13, cart_blue 0.16 0.38 0.75 (models/cartpole.urdf), lit.
bool orange(const Rgb& c) { return c.r > c.g + 25 && c.g > c.b + 25; }
bool blue(const Rgb& c) { return c.b > c.r + 50 && c.b > c.g + 25; }
bool green(const Rgb& c) { return c.g > c.r + 50 && c.g > c.b + 40; }
bool red(const Rgb& c) { return c.r > c.g + 80 && c.r > c.b + 80; }

TEST_F(SceneRendererTest, PoleTipAndCartCentreLandOnTheirMaterialColours) {
  SceneRenderer renderer(model_, {}, OverlayScales{}, settings_, "unit", 0.0);
  renderer.render(state_);
  const Eigen::Isometry3d X_W_pole = link_pose_in_world(model_, model_.pole_link, state_.q);
  const Eigen::Isometry3d X_W_cart = link_pose_in_world(model_, model_.cart_link, state_.q);
  // 2 cm below the tip along the rod (the tip itself is the rod's edge).
  const Eigen::Vector3d near_tip = X_W_pole * Eigen::Vector3d(0, 0, 0.98);
  EXPECT_TRUE(near_projection(renderer, near_tip, 1, orange));
  const Eigen::Vector3d cart_centre = X_W_cart * Eigen::Vector3d(0, 0, -0.05);
  EXPECT_TRUE(near_projection(renderer, cart_centre, 0, blue));
  // Where the pole would be if it were upright is not orange: the pose really comes from theta.
  const Eigen::Vector3d upright_tip = X_W_cart * Eigen::Vector3d(0, 0, 0.98);
  EXPECT_FALSE(near_projection(renderer, upright_tip, 1, orange));
  EXPECT_NEAR(renderer.pole_tip_in_pole_frame().z(), 1.0, 1e-12);
}

TEST_F(SceneRendererTest, FrameIsNotBlankAndTheHudStandsOut) {
  SceneRenderer renderer(model_, {}, OverlayScales{}, settings_, "unit", 0.0);
  renderer.render(state_);
  const Eigen::Vector3i sky = (SceneRenderer::background_color() * 255.0f).array().round().cast<int>();
  auto is_background = [&](const Rgb& c) {
    return std::abs(c.r - sky.x()) < 6 && std::abs(c.g - sky.y()) < 6 && std::abs(c.b - sky.z()) < 6;
  };
  long background = 0;
  for (int r = 0; r < renderer.height(); ++r)
    for (int c = 0; c < renderer.width(); ++c) background += is_background(pixel(renderer, c, r)) ? 1 : 0;
  const long total = static_cast<long>(renderer.width()) * renderer.height();
  EXPECT_GT(background, total / 10);  // sky is visible
  EXPECT_LT(background, total * 9 / 10);  // and so is the scene

  const Eigen::Vector4d hud = renderer.hud_rectangle();
  long panel_pixels = 0, differing = 0, bright_text = 0;
  for (int r = static_cast<int>(hud[1]) + 1; r < static_cast<int>(hud[1] + hud[3]) - 1; ++r) {
    for (int c = static_cast<int>(hud[0]) + 1; c < static_cast<int>(hud[0] + hud[2]) - 1; ++c) {
      const Rgb p = pixel(renderer, c, r);
      ++panel_pixels;
      differing += is_background(p) ? 0 : 1;
      bright_text += (p.r > 200 && p.g > 200 && p.b > 200) ? 1 : 0;
    }
  }
  EXPECT_GT(differing, panel_pixels * 9 / 10);
  EXPECT_GT(bright_text, 50);  // glyphs, not just a dark panel
}

TEST_F(SceneRendererTest, ArrowsShowTheAppliedForceAndTheDisturbance) {
  DisturbanceDrawing phi;  // pole_tip_tangent, as paper_phi draws
  phi.label = "phi";
  OverlayScales scales;
  scales.cart_force_reference = 10.0;
  scales.disturbance_references = {10.0};
  SceneRenderer renderer(model_, {phi}, scales, settings_, "unit", 0.0);
  state_.cart_force = 10.0;  // full length, along +x
  state_.disturbance_values = {10.0};
  renderer.render(state_);
  const Eigen::Isometry3d X_W_cart = link_pose_in_world(model_, model_.cart_link, state_.q);
  // The force arrow starts at the cart's +x face (0.15 m from its centre) and is 0.6 m long.
  const Eigen::Vector3d on_force_arrow = X_W_cart * Eigen::Vector3d(0.15 + 0.3, 0, -0.05);
  EXPECT_TRUE(near_projection(renderer, on_force_arrow, 1, green));
  // The disturbance: tangential at the tip, toward +theta (a_W x r for a_W = +y, r along the pole).
  const Eigen::Isometry3d X_W_pole = link_pose_in_world(model_, model_.pole_link, state_.q);
  const Eigen::Vector3d tip = X_W_pole * Eigen::Vector3d(0, 0, 1.0);
  const Eigen::Vector3d tangent = Eigen::Vector3d::UnitY().cross(tip - X_W_pole.translation()).normalized();
  EXPECT_TRUE(near_projection(renderer, tip + 0.25 * tangent, 1, red));
  EXPECT_FALSE(near_projection(renderer, tip - 0.25 * tangent, 1, red));
}

// tests/data/urdf/mesh_visuals.urdf: the cart a box STL relative to the URDF, the pole a
// 0.04 x 0.04 x 1 m rod STL in the package tests/data/meshes/packages/demo_description.
class MeshSceneTest : public SceneRendererTest {
 protected:
  MeshSceneTest() : mesh_model_(load_model("tests/data/urdf/mesh_visuals.urdf")) {
    settings_.package_paths = {"tests/data/meshes/packages"};
  }

  std::string construction_error(const ModelDescription& model) const {
    try {
      SceneRenderer renderer(model, {}, OverlayScales{}, settings_, "unit", 0.0);
      ADD_FAILURE() << "the renderer was built";
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }

  Visual& visual_of(ModelDescription& model, int link) {
    return model.links[static_cast<size_t>(link)].visuals.front();
  }

  ModelDescription mesh_model_;
};

TEST_F(MeshSceneTest, MeshVisualsAreDrawnInTheirMaterialsWhereTheirLinksAre) {
  SceneRenderer renderer(mesh_model_, {}, OverlayScales{}, settings_, "unit", 0.0);
  renderer.render(state_);
  const Eigen::Isometry3d X_W_pole = link_pose_in_world(mesh_model_, mesh_model_.pole_link, state_.q);
  const Eigen::Isometry3d X_W_cart = link_pose_in_world(mesh_model_, mesh_model_.cart_link, state_.q);
  const Eigen::Vector3d near_tip = X_W_pole * Eigen::Vector3d(0, 0, 0.97);
  const Eigen::Vector3d mid_pole = X_W_pole * Eigen::Vector3d(0, 0, 0.5);
  EXPECT_TRUE(near_projection(renderer, near_tip, 1, orange));
  EXPECT_TRUE(near_projection(renderer, mid_pole, 0, orange));
  EXPECT_TRUE(near_projection(renderer, X_W_cart * Eigen::Vector3d(0, 0, -0.05), 0, blue));
  // The tip is the rod's farthest vertex: 1 m up, at a corner of its 4 cm square end.
  EXPECT_NEAR(renderer.pole_tip_in_pole_frame().z(), 1.0, 1e-6);
  EXPECT_NEAR(renderer.pole_tip_in_pole_frame().head<2>().norm(), std::sqrt(2.0) * 0.02, 1e-6);

  // Without the pole's visual the same pixels show no pole.
  ModelDescription without_pole = mesh_model_;
  without_pole.links[static_cast<size_t>(without_pole.pole_link)].visuals.clear();
  SceneRenderer bare(without_pole, {}, OverlayScales{}, settings_, "unit", 0.0);
  bare.render(state_);
  EXPECT_FALSE(near_projection(bare, near_tip, 1, orange));
  EXPECT_FALSE(near_projection(bare, mid_pole, 1, orange));
}

TEST_F(MeshSceneTest, TheMeshScaleSizesTheDrawingAndThePoleTip) {
  visual_of(mesh_model_, mesh_model_.pole_link).geometry.mesh_scale = {1.0, 1.0, 1.4};
  SceneRenderer renderer(mesh_model_, {}, OverlayScales{}, settings_, "unit", 0.0);
  renderer.render(state_);
  EXPECT_NEAR(renderer.pole_tip_in_pole_frame().z(), 1.4, 1e-6);
  const Eigen::Isometry3d X_W_pole = link_pose_in_world(mesh_model_, mesh_model_.pole_link, state_.q);
  EXPECT_TRUE(near_projection(renderer, X_W_pole * Eigen::Vector3d(0, 0, 1.35), 1, orange));  // past 1 m
  EXPECT_FALSE(near_projection(renderer, X_W_pole * Eigen::Vector3d(0, 0, 1.5), 1, orange));
}

TEST_F(MeshSceneTest, AMeshThatCannotBeFoundNamesTheLinkTheVisualTheReferenceAndWhy) {
  settings_.package_paths.clear();
  EXPECT_THAT(construction_error(mesh_model_),
              AllOf(HasSubstr("link 'pole'"), HasSubstr("visual 1"),
                    HasSubstr("mesh 'package://demo_description/meshes/pole.stl'"),
                    HasSubstr("tests/data/urdf/mesh_visuals.urdf"), HasSubstr("no package paths given"),
                    HasSubstr("--package-path")));

  settings_.package_paths = {"tests/data/meshes/packages"};
  visual_of(mesh_model_, mesh_model_.cart_link).geometry.mesh_filename = "../meshes/absent.stl";
  EXPECT_THAT(construction_error(mesh_model_),
              AllOf(HasSubstr("link 'cart'"), HasSubstr("visual 1"), HasSubstr("mesh '../meshes/absent.stl'"),
                    HasSubstr("tried tests/data/meshes/absent.stl")));
}

TEST_F(MeshSceneTest, AMeshThatCannotBeReadNamesTheLinkTheFileAndAssimpsReason) {
  visual_of(mesh_model_, mesh_model_.cart_link).geometry.mesh_filename = "../meshes/truncated.stl";
  EXPECT_THAT(construction_error(mesh_model_),
              AllOf(HasSubstr("link 'cart'"), HasSubstr("mesh '../meshes/truncated.stl'"),
                    HasSubstr("tests/data/meshes/truncated.stl: cannot read the mesh (assimp: ")));
}

}  // namespace
}  // namespace cartpole
