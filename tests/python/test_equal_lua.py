"""Every function's results through Python equal the Lua API's on the same inputs, bit for bit:
the same computation runs in `hoplab -e` (printing %.17g, exact for doubles) and in Python."""
import numpy as np
import pytest

import hoplab
from conftest import PRINT, lua, lua_numbers

ALPHA = "hop.deg(24.3)"


def exact(values):
    return [float("%.17g" % v) for v in values]


def test_slip_step():
    lua_values = lua_numbers(PRINT + "local r = hop.slip{k = 4500}:step{y = 0.5, vx = 2.5, alpha = "
                             + ALPHA + "} p(r.x, r.y, r.vx, r.E, r.stance_time, r.flight_time)")
    r = hoplab.slip(k=4500).step(y=0.5, vx=2.5, alpha=hoplab.deg(24.3))
    assert r.ok
    assert exact([r.x, r.y, r.vx, r.E, r.stance_time, r.flight_time]) == lua_values


def test_slip_trajectory_trace_columns():
    chunk = (PRINT + "local run = hop.slip{}:trajectory{y = 0.5, vx = 2.5, alpha = " + ALPHA +
             ", steps = 2} for _, v in ipairs(run.trace:column('y')) do p(v) end "
             "for _, v in ipairs(run.trace:column('F_leg')) do p(v) end")
    run = hoplab.slip().trajectory(y=0.5, vx=2.5, alpha=hoplab.deg(24.3), steps=2)
    assert run.ok and len(run.hops) == 2
    assert exact(np.concatenate([run.trace["y"], run.trace["F_leg"]])) == lua_numbers(chunk)


def test_apex_map_over_a_numpy_array_of_heights():
    heights = np.linspace(0.3, 0.6, 13)
    lua_heights = "{" + ", ".join("%.17g" % y for y in heights) + "}"  # the same doubles
    chunk = (PRINT + "local m = hop.slip{}:apex_map{y = " + lua_heights + ", alpha = "
             "hop.deg(24), E = 43.4} for _, v in ipairs(m:column('y_next')) do p(v) end")
    trace = hoplab.slip().apex_map(y=heights, alpha=hoplab.deg(24), E=43.4)
    assert isinstance(trace, hoplab.Trace)
    np.testing.assert_array_equal(trace["y"], heights)
    y_next = trace["y_next"]
    assert exact(y_next[np.isfinite(y_next)]) == [v for v in lua_numbers(chunk) if v == v]


def test_fixed_points_and_basin():
    chunk = (PRINT + "local m = hop.slip{} for _, f in ipairs(m:fixed_points{alpha = hop.deg(24), "
             "E = 43.4}) do p(f.y, f.vx, f.slope) end")
    points = hoplab.slip().fixed_points(alpha=hoplab.deg(24), E=43.4)
    assert points, "the Fig. 2 energy has fixed points"
    assert exact([v for f in points for v in (f.y, f.vx, f.slope)]) == lua_numbers(chunk)
    assert isinstance(points[0].stable, bool)


def test_slipic_step_on_a_leg():
    chunk = (PRINT + "local r = hop.slipic{leg = hop.leg{}}:step{y = 0.5, vx = 2.5, alpha = "
             "hop.deg(18.5)} p(r.y, r.vx, r.loss, r.dl)")
    r = hoplab.slipic(leg=hoplab.leg()).step(y=0.5, vx=2.5, alpha=hoplab.deg(18.5))
    assert exact([r.y, r.vx, r.loss, r.dl]) == lua_numbers(chunk)


def test_terrain_and_deadbeat_plan():
    steps = "{{x = 0, h = 0}, {x = 1.25, h = -0.08}, {x = 2.65, h = 0.08}}"
    chunk = (PRINT + "local g = hop.terrain.steps(" + steps + ") p(g:height(1.3), g:height(3)) "
             "local d = hop.deadbeat{model = hop.slip{}} local plan = d:plan{apex = {y = 0.5, "
             "vx = 2.5}, target = {y = 0.5, vx = 2.5}} p(plan.alpha)")
    ground = hoplab.terrain.steps([{"x": 0, "h": 0}, {"x": 1.25, "h": -0.08},
                                   {"x": 2.65, "h": 0.08}])
    planner = hoplab.deadbeat(model=hoplab.slip())
    plan = planner.plan(apex={"y": 0.5, "vx": 2.5}, target={"y": 0.5, "vx": 2.5})
    assert exact([ground.height(1.3), ground.height(3), plan.alpha]) == lua_numbers(chunk)


def test_legsim_run_with_the_planner_and_knee_torque():
    chunk = (PRINT + "local sim = hop.legsim{} local run = sim:run{y = 0.5, vx = 2.5, steps = 2, "
             "planner = hop.deadbeat{model = sim:model()}} local kt = hop.knee_torque{trace = "
             "run.trace} p(run.hops[2].y, run.hops[2].alpha, kt.stored_work, kt.stiffness, #run.trace)")
    sim = hoplab.legsim()
    run = sim.run(y=0.5, vx=2.5, steps=2, planner=hoplab.deadbeat(model=sim.model()))
    assert run.ok, run.reason
    kt = hoplab.knee_torque(trace=run.trace)
    assert exact([run.hops[1].y, run.hops[1].alpha, kt.stored_work, kt.stiffness,
                  len(run.trace)]) == lua_numbers(chunk)


def test_sweep_rows():
    chunk = (PRINT + "local t = hop.sweep{model = hop.slip{}, alpha = {0.38, 0.42}, E = 43.4, "
             "y = {0.45, 0.6}, basins = false, threads = 1} for _, v in ipairs(t:column('y')) do "
             "p(v) end")
    trace = hoplab.sweep(model=hoplab.slip(), alpha=[0.38, 0.42], E=43.4, y=[0.45, 0.6],
                         basins=False, threads=1)
    table = trace[0] if isinstance(trace, tuple) else trace
    assert exact(table["y"]) == lua_numbers(chunk)


def test_viability_kernel():
    chunk = (PRINT + "local v = hop.viability{model = hop.slip{}, state = {y = {0.3, 0.4, 0.5, "
             "0.6}}, E = 43.4, action = {alpha = {0.3, 0.4, 0.5}}, progress = false} "
             "p(v.kernel_size, v.viable_pairs, v.kernel_lower, v.kernel_upper)")
    v = hoplab.viability(model=hoplab.slip(), state={"y": [0.3, 0.4, 0.5, 0.6]}, E=43.4,
                         action={"alpha": [0.3, 0.4, 0.5]}, progress=False)
    assert exact([v.kernel_size, v.viable_pairs, v.kernel_lower, v.kernel_upper]) == \
        lua_numbers(chunk)


def test_map_with_a_python_function_as_fn():
    # hop.map calls fn for each job; a Python callable serves as well as a Lua function.
    chunk = PRINT + ("local t = hop.map{n = 4, fn = function(job) return {v = job * 2.5, "
                     "w = hop.deg(job)} end} for i = 1, #t do p(t:row(i).v, t:row(i).w) end")
    rows, failed = hoplab.map(n=4, fn=lambda job, i: {"v": job * 2.5, "w": hoplab.deg(job)})
    assert failed == []
    assert exact([x for i in range(4) for x in (rows["v"][i], rows["w"][i])]) == lua_numbers(chunk)


def test_to_csv_writes_what_lua_writes(tmp_cwd):
    lua("hop.slip{}:trajectory{y = 0.5, vx = 2.5, alpha = " + ALPHA + "}.trace:csv('lua.csv')",
        cwd=tmp_cwd)
    path = hoplab.slip().trajectory(y=0.5, vx=2.5, alpha=hoplab.deg(24.3)).trace.to_csv("py.csv")
    assert path.endswith("py.csv")
    assert (tmp_cwd / "py.csv").read_bytes() == (tmp_cwd / "lua.csv").read_bytes()
    assert (tmp_cwd / "py.csv.json").exists() or any(tmp_cwd.glob("py*.json"))


def test_basin_of_a_stable_slipic_gait():
    chunk = (PRINT + "for _, b in ipairs(hop.slipic{}:basin{alpha = hop.deg(12), E = 35, n = 60}) "
             "do p(b.y, b.vx, b.slope, b.lower, b.upper, b.measure) end")
    basins = hoplab.slipic().basin(alpha=hoplab.deg(12), E=35, n=60)
    assert basins, "SLIPic has a stable gait at 12 deg, 35 J"
    values = [v for b in basins for v in (b.y, b.vx, b.slope, b.lower, b.upper, b.measure)]
    assert exact(values) == lua_numbers(chunk)


def test_periodic_scan_rows():
    chunk = (PRINT + "local tr = hop.periodic_scan{model = hop.slip{}, y = 0.5, vx = hop.range(2, 3, "
             "3), n = 16, progress = false} for _, c in ipairs({'vx', 'alpha', 'slope'}) do "
             "for _, v in ipairs(tr:column(c)) do p(v) end end")
    trace, failed = hoplab.periodic_scan(model=hoplab.slip(), y=0.5, vx=hoplab.range(2, 3, 3),
                                         n=16, progress=False)
    assert len(failed) == 0
    values = np.concatenate([trace["vx"], trace["alpha"], trace["slope"]])
    assert len(trace) >= 3
    assert [repr(v) for v in exact(values)] == [repr(v) for v in lua_numbers(chunk)]


def test_largest_stable_speed_rows():
    chunk = (PRINT + "local tr = hop.largest_stable_speed{model = hop.slipic{}, E = {30, 35}, "
             "alpha_min = hop.deg(5), alpha_max = hop.deg(25), n_alpha = 6, y = hop.range(0.3, "
             "0.6, 12), refinements = 1} for _, c in ipairs({'vx', 'y', 'alpha'}) do "
             "for _, v in ipairs(tr:column(c)) do p(v) end end")
    trace = hoplab.largest_stable_speed(model=hoplab.slipic(), E=[30, 35],
                                        alpha_min=hoplab.deg(5), alpha_max=hoplab.deg(25),
                                        n_alpha=6, y=hoplab.range(0.3, 0.6, 12), refinements=1)
    values = np.concatenate([trace["vx"], trace["y"], trace["alpha"]])
    assert [repr(v) for v in exact(values)] == [repr(v) for v in lua_numbers(chunk)]


def test_a_horizon_plan_over_random_steps():
    chunk = (PRINT + "local g = hop.terrain.random_steps{seed = 4, length = 6, width = 0.5, "
             "max_height = 0.04} local d = hop.deadbeat{model = hop.slipic{}, horizon = 2, "
             "foothold_margin = 0.02, vx_tolerance = 0.2} local plan = d:plan{apex = {y = 0.5, "
             "vx = 2.2}, target = {y = 0.5, vx = 2.2}, terrain = g} p(plan.alpha, plan.dE, "
             "plan.foothold_x)")
    ground = hoplab.terrain.random_steps(seed=4, length=6, width=0.5, max_height=0.04)
    planner = hoplab.deadbeat(model=hoplab.slipic(), horizon=2, foothold_margin=0.02,
                              vx_tolerance=0.2)
    plan = planner.plan(apex={"y": 0.5, "vx": 2.2}, target={"y": 0.5, "vx": 2.2}, terrain=ground)
    assert exact([plan.alpha, plan.dE, plan.foothold_x]) == lua_numbers(chunk)


def test_plot_writes_the_bytes_lua_writes(tmp_cwd):
    lua("local run = hop.slip{}:trajectory{y = 0.5, vx = 2.5, alpha = " + ALPHA + ", steps = 1} "
        "hop.plot{trace = run.trace, y = {'y', 'vx'}, out = 'lua.svg', title = 'apex'}",
        cwd=tmp_cwd)
    run = hoplab.slip().trajectory(y=0.5, vx=2.5, alpha=hoplab.deg(24.3), steps=1)
    hoplab.plot(trace=run.trace, y=["y", "vx"], out="python.svg", title="apex")
    assert (tmp_cwd / "python.svg").read_bytes() == (tmp_cwd / "lua.svg").read_bytes()


def test_a_short_leg_fit():
    chunk = (PRINT + "local r = hop.fit_leg{targets = {'fig2_alpha', 'fig2_l0_plus'}, free = "
             "{'thigh.mass', 'shank.length'}, max_evaluations = 6, restarts = 0, quiet = true} "
             "p(r.cost, r.start_cost, r.evaluations)")
    r = hoplab.fit_leg(targets=["fig2_alpha", "fig2_l0_plus"], free=["thigh.mass", "shank.length"],
                       max_evaluations=6, restarts=0, quiet=True)
    assert exact([r.cost, r.start_cost, r.evaluations]) == lua_numbers(chunk)
    assert isinstance(r.leg, hoplab.Leg)
