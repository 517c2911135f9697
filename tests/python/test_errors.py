"""Bad input through Python: the Lua API's message with Python names, as hoplab.InputError (a
ValueError) or hoplab.InputTypeError (also a TypeError); never a crash. The bad-input cases of
the Lua suite (tests/lua/*_test.cpp) are replayed: the expected message is the one the same call
raises in Lua now, run through the hoplab command."""
import numpy as np
import pytest

import hoplab
from conftest import lua_error

# (Lua pcall arguments, the same call in Python): from tests/lua/hardening_test.cpp,
# input_edges_test.cpp, legsim_binding_test.cpp, leg_binding_test.cpp, fit_binding_test.cpp.
LUA_SUITE_CASES = [
    ("hop.slip, {rtol = 1e-300}", lambda: hoplab.slip(rtol=1e-300)),
    ("hop.slipic, {atol = 1e-16}", lambda: hoplab.slipic(atol=1e-16)),
    ("hop.leg, {thigh = 3}", lambda: hoplab.leg(thigh=3)),
    ("hop.leg, {knee = 'sideways'}", lambda: hoplab.leg(knee="sideways")),
    ("hop.leg, {preset = 'nope'}", lambda: hoplab.leg(preset="nope")),
    ("hop.legsim, {dt = 0}", lambda: hoplab.legsim(dt=0)),
    ("hop.legsim, {g = 1e300}", lambda: hoplab.legsim(g=1e300)),
    ("hop.legsim, {mu = -1}", lambda: hoplab.legsim(mu=-1)),
    ("hop.legsim, {clearance = 0 / 0}", lambda: hoplab.legsim(clearance=float("nan"))),
    ("hop.legsim, {knee_torque_limit = 0}", lambda: hoplab.legsim(knee_torque_limit=0)),
    ("hop.legsim, {hip_speed_limit = -math.huge}",
     lambda: hoplab.legsim(hip_speed_limit=-float("inf"))),
    ("hop.legsim, {trace_dt = 1e-9}", lambda: hoplab.legsim(trace_dt=1e-9)),
    ("hop.knee_torque, {hop = 1}", lambda: hoplab.knee_torque(hop=1)),
    ("hop.trace, {columns = 5}", lambda: hoplab.trace(columns=5)),
    ("hop.fit_leg, {dt = 1e-7}", lambda: hoplab.fit_leg(dt=1e-7)),
    ("hop.fit_leg, {out = ''}", lambda: hoplab.fit_leg(out="")),
    ("hop.leg_readouts, {leg = 3}", lambda: hoplab.leg_readouts(leg=3)),
    ("hop.terrain.random_steps, {length = 10, width = 0.6, max_height = 50}",
     lambda: hoplab.terrain.random_steps(length=10, width=0.6, max_height=50)),
    ("hop.terrain.random_steps, {length = 1e7, width = 0.6, max_height = 0.05}",
     lambda: hoplab.terrain.random_steps(length=1e7, width=0.6, max_height=0.05)),
    ("hop.animate, {run = 5, out = 'x.html'}", lambda: hoplab.animate(run=5, out="x.html")),
    ("hop.slip, {k = -5}", lambda: hoplab.slip(k=-5)),
    ("hop.slip, {kk = 1}", lambda: hoplab.slip(kk=1)),
    ("hop.terrain.steps, 5", lambda: hoplab.terrain.steps(5)),
]


@pytest.mark.parametrize("lua_call, python_call", LUA_SUITE_CASES,
                         ids=[case[0] for case in LUA_SUITE_CASES])
def test_the_lua_suites_bad_input_raises_the_same_message(lua_call, python_call):
    expected = lua_error(lua_call).replace("hop.", "hoplab.")
    with pytest.raises(hoplab.InputError) as raised:
        python_call()
    assert str(raised.value) == expected
    assert isinstance(raised.value, ValueError)


def test_a_method_error_names_the_python_method():
    expected = lua_error("function() return hop.slip{}:step{y = 0.5, vx = 2.5, alpha = 2} end")
    with pytest.raises(hoplab.InputError) as raised:
        hoplab.slip().step(y=0.5, vx=2.5, alpha=2)
    message = str(raised.value)
    assert message == expected.split(": ", 1)[1].replace("slip:step", "Slip.step")
    assert message.startswith("Slip.step: alpha must be in (-pi/2, pi/2), got 2")


def test_misspelt_keyword_is_a_type_error_with_a_suggestion():
    with pytest.raises(TypeError, match=r"hoplab.slip: unknown option kk; did you mean 'k'"):
        hoplab.slip(kk=4000)


def test_out_of_rule_names_function_parameter_rule_and_value():
    with pytest.raises(ValueError, match=r"^hoplab.slip: k must be > 0, got -5$") as raised:
        hoplab.slip(k=-5)
    assert not isinstance(raised.value, TypeError)


def test_wrong_type_is_a_type_error():
    with pytest.raises(hoplab.InputTypeError, match=r'hoplab.slip: k must be a number, got "abc"'):
        hoplab.slip(k="abc")


@pytest.mark.parametrize("value, shown", [(float("nan"), "nan"), (float("inf"), "inf"),
                                          (-float("inf"), "-inf")])
def test_non_finite_numbers_are_refused(value, shown):
    with pytest.raises(hoplab.InputError, match=r"alpha must be finite and in .*, got %s" % shown):
        hoplab.slip().step(y=0.5, vx=2.5, alpha=value)


def test_numpy_wrong_dtype_and_shape():
    model = hoplab.slip()
    with pytest.raises(TypeError, match=r"hoplab.sweep: y must be a float64 array .* got a int64"):
        hoplab.sweep(model=model, alpha=[0.4], E=43.4, y=np.arange(3))
    with pytest.raises(ValueError, match=r"Slip.apex_map: y must be a 1-D array .* got shape \(2, 2\)"):
        model.apex_map(y=np.zeros((2, 2)), alpha=0.4, E=43.4)


def test_none_for_a_required_value():
    with pytest.raises(hoplab.InputTypeError, match=r"Slip.step: alpha must be given .* got nil"):
        hoplab.slip().step(y=0.5, vx=2.5, alpha=None)


def test_an_object_of_another_class():
    with pytest.raises(hoplab.InputTypeError, match=r"hoplab.legsim: leg must be a hoplab.Leg, got "
                                                    r"hoplab.Slip"):
        hoplab.legsim(leg=hoplab.slip())
    with pytest.raises(hoplab.InputTypeError, match=r"Slip.step: self must be a hoplab.Slip, got a "
                                                    r"hoplab.Leg"):
        hoplab.Slip.step(hoplab.leg(), y=0.5)
    with pytest.raises(hoplab.InputTypeError, match=r"self must be a hoplab.Slip, got a int"):
        hoplab.Slip.step(5, y=0.5)


def test_a_value_with_no_lua_form():
    with pytest.raises(TypeError, match=r"hoplab.slip: k: cannot pass a set to hoplab"):
        hoplab.slip(k={1, 2})


def test_positional_arguments_to_an_options_function():
    with pytest.raises(TypeError, match=r"hoplab.slip: takes keyword arguments only"):
        hoplab.slip(4000)


def test_a_python_callback_error_is_raised_as_python_raised_it():
    def ground(x):
        raise RuntimeError("no ground at %g" % x)

    with pytest.raises(RuntimeError, match=r"no ground at"):
        hoplab.slip().step(y=0.5, vx=2.5, alpha=0.42, terrain=ground)
