"""The Python face is generated from the Lua API's specs: every hop.* function and every method
has its Python twin with the same name, options, defaults and docs."""
import inspect
import re

import pytest

import hoplab

ISSUE_NAMES = ["slip", "slipic", "leg", "legsim", "deadbeat", "sweep", "viability",
               "knee_torque", "animate", "view", "fit_leg", "trace", "deg", "todeg", "range"]


def test_every_hop_function_of_the_api_reference_exists_in_python():
    with open(hoplab_source("docs/API.md")) as reference:
        names = re.findall(r"^### `hop\.([a-z][\w.]*)`", reference.read(), re.MULTILINE)
    assert len(names) > 15
    for name in names:
        target = hoplab
        for part in name.split("."):
            target = getattr(target, part)
        assert callable(target), name
        assert target.__doc__.startswith("hoplab." + name + "(")


def test_every_method_of_the_api_reference_exists_in_python():
    with open(hoplab_source("docs/API.md")) as reference:
        headings = re.findall(r"^### (`\w+:\w+`.*)$", reference.read(), re.MULTILINE)
    classes = {"slip": hoplab.Slip, "slipic": hoplab.Slipic, "legsim_model": hoplab.LegSimModel,
               "legsim": hoplab.LegSim, "leg": hoplab.Leg, "terrain": hoplab.Terrain,
               "trace": hoplab.Trace, "deadbeat": hoplab.Deadbeat}
    for heading in headings:
        for prefix, method in re.findall(r"`(\w+):(\w+)`", heading):
            if method.startswith("__"):
                continue
            assert callable(getattr(classes[prefix], method)), prefix + ":" + method


def hoplab_source(path):
    import os
    return os.path.join(os.environ["HOPLAB_SOURCE_DIR"], path)


@pytest.mark.parametrize("name", ISSUE_NAMES)
def test_the_issues_functions_exist(name):
    assert callable(getattr(hoplab, name))


def test_signature_and_docstring_come_from_the_spec():
    signature = inspect.signature(hoplab.slip)
    assert signature.parameters["k"].default == 4000
    assert signature.parameters["k"].kind is inspect.Parameter.KEYWORD_ONLY
    assert signature.parameters["spring"].default == "linear"
    doc = hoplab.slip.__doc__
    assert "k : float [N/m], default 4000" in doc
    assert "must be > 0" in doc
    step = inspect.signature(hoplab.Slip.step)
    assert step.parameters["y"].default is inspect.Parameter.empty  # required
    assert "alpha : float [rad], required" in hoplab.Slip.step.__doc__
    assert ">>> r = hoplab.slip().step(y=0.5, vx=2.5, alpha=hoplab.deg(24.3))" in \
        hoplab.Slip.step.__doc__
    positional = inspect.signature(hoplab.terrain.steps)
    assert list(positional.parameters) == ["steps"]


def test_defaults_are_the_lua_defaults():
    # The options a call leaves out take the spec's defaults, in C++: the same model either way.
    a = hoplab.slip().step(y=0.5, vx=2.5, alpha=0.42)
    b = hoplab.slip(m=5.4, l0=0.3, g=9.81, k=4000).step(y=0.5, vx=2.5, alpha=0.42)
    assert a.y == b.y and a.vx == b.vx


def test_positional_functions_take_keywords_too():
    assert hoplab.deg(180) == hoplab.deg(degrees=180)
    assert hoplab.todeg(hoplab.deg(30)) == pytest.approx(30, rel=1e-15)


def test_run_result_fields():
    run = hoplab.slip().trajectory(y=0.5, vx=2.5, alpha=hoplab.deg(24.3), steps=2)
    assert run.ok is True and run.failure is None
    assert len(run.hops) == 2 and run.hops[0].alpha == pytest.approx(hoplab.deg(24.3))
    assert isinstance(run.trace, hoplab.Trace) and isinstance(run.terrain, hoplab.Terrain)
    fall = hoplab.slip().trajectory(y=0.31, vx=0.1, alpha=1.2, steps=3)
    assert fall.ok is False and isinstance(fall.failure, str) and fall.reason


def test_repr_uses_the_lua_text():
    assert repr(hoplab.slip()).startswith("<hoplab hoplab.Slip")


def test_every_option_of_every_spec_is_in_its_docstring_and_signature():
    classes = {spec["name"]: spec for spec in hoplab.session().class_specs()}
    owners = {method: cls for cls, spec in classes.items() for method in spec["methods"]}
    checked = 0
    for spec in hoplab.session().function_specs():
        name = spec["name"]
        if name.startswith("hop."):
            target = hoplab
            for part in name.split(".")[1:]:
                target = getattr(target, part)
        elif name in owners:
            target = getattr(getattr(hoplab, owners[name].split(".")[1]), name.split(":")[1])
        else:
            continue  # help(), metamethods
        parameters = inspect.signature(target).parameters
        for param in spec["params"]:
            unit = " [%s]" % param["unit"] if param["unit"] else ""
            assert "\n%s : " % param["name"] in target.__doc__, (name, param["name"])
            assert unit in target.__doc__
            assert param["name"] in parameters or "options" in parameters, (name, param["name"])
        checked += 1
    assert checked > 40
