"""The package as a whole: every public name documented, the stubs naming every public name."""

import ast
import pathlib

import cartpole
import cartpole.campaign
import cartpole.gym
import cartpole.spaces


def public_names(module):
    return [name for name in getattr(module, "__all__", dir(module)) if not name.startswith("_")]


def test_every_public_name_has_a_docstring():
    undocumented = []
    for name in public_names(cartpole):
        value = getattr(cartpole, name)
        if callable(value) and not (value.__doc__ or "").strip():
            undocumented.append(name)
        if isinstance(value, type):
            for member, attribute in vars(value).items():
                if member.startswith("_"):
                    continue
                if not (getattr(attribute, "__doc__", None) or "").strip():
                    undocumented.append(f"{name}.{member}")
    for function in (cartpole.campaign.run, cartpole.campaign.load, cartpole.spaces.make_box):
        if not (function.__doc__ or "").strip():
            undocumented.append(function.__qualname__)
    for cls in (cartpole.gym.CartPoleEnv, cartpole.gym.VectorEnv, cartpole.spaces.Box, cartpole.campaign.Campaign):
        for member, attribute in vars(cls).items():
            if not member.startswith("_") and callable(attribute) and not (attribute.__doc__ or "").strip():
                undocumented.append(f"{cls.__name__}.{member}")
    assert undocumented == []


def test_help_of_run_reads_like_the_readme():
    assert "run(scenario, controller=None, out=None, video=False) -> RunResult" in cartpole.run.__doc__
    assert "update(sensed) -> force" in cartpole.run.__doc__


def test_the_stub_names_every_public_name_of_the_extension():
    stub = pathlib.Path(cartpole.__file__).with_name("_cartpole.pyi")
    assert stub.is_file()
    tree = ast.parse(stub.read_text())
    stubbed = {node.name for node in tree.body if isinstance(node, (ast.ClassDef, ast.FunctionDef))}
    assert set(cartpole.__all__) <= stubbed
    for name in cartpole.__all__:
        value = getattr(cartpole, name)
        if not isinstance(value, type) or name == "Error":
            continue
        cls = next(node for node in tree.body if isinstance(node, ast.ClassDef) and node.name == name)
        members = {node.name for node in cls.body if isinstance(node, ast.FunctionDef)}
        public = {m for m in vars(value) if not m.startswith("_")}
        assert public <= members, f"{name}: {sorted(public - members)} missing from the stub"


def test_the_vector_env_stub_names_its_public_methods():
    stub = pathlib.Path(cartpole.__file__).with_name("vector_env.pyi")
    tree = ast.parse(stub.read_text())
    cls = next(node for node in tree.body if isinstance(node, ast.ClassDef) and node.name == "VectorEnv")
    members = {node.name for node in cls.body if isinstance(node, ast.FunctionDef)}
    public = {m for m, v in vars(cartpole.gym.VectorEnv).items() if not m.startswith("_") and callable(v)}
    assert public <= members, sorted(public - members)
