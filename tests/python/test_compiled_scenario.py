"""cartpole.compile() and cartpole.Scenario (python/src/scenario_binding.cc)."""

import pytest

import cartpole


def test_compile_resolves_every_field_and_applies_overrides(pd_scenario_path):
    scenario = cartpole.compile(pd_scenario_path, overrides={"duration": 0.5, "controller.kp_theta": 50})
    assert scenario.name == "pd_noisy"
    assert scenario.duration == 0.5
    assert scenario.controller_type == "pd"
    assert scenario.control_period == pytest.approx(0.002)
    assert scenario.force_limit == 8.0
    assert scenario.overrides == ["duration=0.5", "controller.kp_theta=50"]
    assert "kp_theta: 50" in scenario.resolved_yaml
    # Defaults are written out: the gravity the file leaves to its default.
    assert "gravity: 9.8" in scenario.resolved_yaml


def test_scenario_is_immutable(pd_scenario_path):
    scenario = cartpole.compile(pd_scenario_path)
    with pytest.raises(AttributeError):
        scenario.duration = 3.0


def test_model_summary_and_conventions(pd_scenario_path):
    scenario = cartpole.compile(pd_scenario_path)
    assert scenario.model["name"] == "cartpole"
    assert scenario.model["cart_mass"] == 0.5 and scenario.model["pole_mass"] == 0.2
    conventions = scenario.conventions["model_conventions"]
    assert conventions["theta_sign"] == 1 and conventions["cart_direction_world"] == [1.0, 0.0, 0.0]


def test_a_missing_file_names_it(tmp_path):
    missing = str(tmp_path / "nope.yaml")
    with pytest.raises(cartpole.Error, match="nope.yaml"):
        cartpole.compile(missing)


def test_a_bad_override_names_the_file_and_the_field(pd_scenario_path):
    with pytest.raises(cartpole.Error) as refused:
        cartpole.compile(pd_scenario_path, overrides={"duration": -1.0})
    assert "pd_noisy.yaml" in str(refused.value) and "duration" in str(refused.value)
    with pytest.raises(cartpole.Error, match="controller.kp_thta"):
        cartpole.compile(pd_scenario_path, overrides={"controller.kp_thta": 1.0})
    with pytest.raises(cartpole.Error, match="duration"):
        cartpole.compile(pd_scenario_path, overrides={"duration": float("inf")})


def test_an_override_value_of_no_yaml_type_is_a_type_error(pd_scenario_path):
    with pytest.raises(TypeError, match=r"overrides\['duration'\]: expected str, bool, int, float, list or dict, got object"):
        cartpole.compile(pd_scenario_path, overrides={"duration": object()})
    with pytest.raises(TypeError, match="keys are dotted field names"):
        cartpole.compile(pd_scenario_path, overrides={3: 1.0})


def test_list_and_string_overrides_reach_the_scenario(pd_scenario_path):
    scenario = cartpole.compile(pd_scenario_path, overrides={"disturbances[0].windows": [[0.1, 0.2]], "name": "renamed"})
    assert scenario.name == "renamed"
    assert "[0.1, 0.2]" in scenario.resolved_yaml or "- 0.1" in scenario.resolved_yaml


def test_the_resolved_controller_section_and_gravity():
    scenario = cartpole.compile("scenarios/lqr_balance.yaml")
    assert scenario.gravity == 9.8
    controller = scenario.controller
    assert controller["type"] == "lqr" and controller["rate_hz"] == 1000 and controller["q_theta"] == 100
    assert controller["nominal"]["source"] == "model" and controller["nominal"]["pole_com_distance"] == 0.5
