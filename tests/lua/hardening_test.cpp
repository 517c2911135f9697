// Hostile input to the binding layer: metatables reached through the debug library, objects
// collected while a call uses them, callbacks outliving their coroutine, binary chunks, and the
// Ctrl-C request after a caught interrupt. Each case crashed, read freed memory or misbehaved
// before its fix (ASan and UBSan run this suite too).
#include "hoplab/core/interrupt.hpp"
#include "lua_fixture.hpp"

namespace hoplab::lua {
namespace {

using HardeningTest = LuaTest;

TEST_F(HardeningTest, MetatablesAreLockedAndFinalizersCheckTheirObject) {
  EXPECT_EQ(eval("return getmetatable(hop.trace{columns = {'t'}})"), "hop.Trace");
  EXPECT_NE(error_of("setmetatable(hop.trace{columns = {'t'}}, {})"), "");
  // A finalizer called by hand on the wrong value does nothing (it crashed: a null box, or a
  // Leg deleted as a Trace); the objects stay usable.
  Results r = results(R"(
    local tr, leg = hop.trace{columns = {'t'}}, hop.leg{}
    local gc = debug.getmetatable(tr).__gc
    gc({})
    gc(leg)
    gc(io.stdout)
    tr:push{1}
    return {rows = #tr, mass = leg:params().total_mass})");
  EXPECT_EQ(r.num("rows"), 1);
  EXPECT_NEAR(r.num("mass"), 5.4, 1e-12);
  // After its own finalizer ran, an object is dead: a clear error, never freed memory.
  EXPECT_EQ(error_of("local tr = hop.trace{columns = {'t'}} debug.getmetatable(tr).__gc(tr) "
                     "tr:push{1}"),
            "test:1: trace:push: self must be a hop.Trace, got hop.Trace");
}

TEST_F(HardeningTest, ClassesAreRecognisedByTheirTypeNotByAMetatableField) {
  // A script that marks another class's metatable as a model, or gives a userdata a model's
  // metatable, does not make it one (this was a type confusion and a misaligned load).
  EXPECT_EQ(error_of("local l = hop.leg{} debug.getmetatable(l).__hoplab_model = true "
                     "hop.slip{}.step(l, {y = 0.5, vx = 2.5, alpha = 0.3})"),
            "test:1: slip:step: self must be a hopping model, got hop.Leg");
  EXPECT_EQ(error_of("debug.setmetatable(io.stdout, debug.getmetatable(hop.slip{})) "
                     "hop.slip{}.step(io.stdout, {y = 0.5, vx = 2.5, alpha = 0.3})"),
            "test:1: slip:step: self must be a hopping model, got hop.Slip");
}

TEST_F(HardeningTest, ObjectsAnOptionsTableHoldsStayAliveForTheWholeCall) {
  // The terrain function drops the model and the planner from the options table and collects
  // garbage in the middle of the call; the call finishes on objects it anchored.
  Results sweep = results(R"(
    local opts = {model = hop.slip{}, alpha = 0.45, E = 35, y = hop.range(0.28, 0.6, 8),
                  workers = 1}
    opts.terrain = function(x) opts.model = nil collectgarbage() return 0 end
    local tr = hop.sweep(opts)
    return {rows = #tr})");
  EXPECT_GE(sweep.num("rows"), 1);
  Results planned = results(R"(
    local model = hop.slipic{}
    local opts = {y = 0.5, vx = 2.5, steps = 2, planner = hop.deadbeat{model = model}}
    opts.terrain = function(x) opts.planner = nil collectgarbage() return 0 end
    local run = model:trajectory(opts)
    return {ok = run.ok, hops = #run.hops})");
  EXPECT_TRUE(planned.flag("ok"));
  EXPECT_EQ(planned.num("hops"), 2);
}

TEST_F(HardeningTest, ATerrainFunctionOutlivesTheCoroutineThatMadeIt) {
  Results r = results(R"(
    local make = coroutine.wrap(function() return function(x) return 0.02 end end)
    local model = hop.slip{terrain = make()}
    make = nil
    collectgarbage() collectgarbage()
    local step = model:step{y = 0.5, vx = 2.5, alpha = 0.4}
    -- called from inside a coroutine too
    local inside = coroutine.wrap(function() return model:step{y = 0.5, vx = 2.5, alpha = 0.4} end)()
    return {ok = step.ok, foot_y = step.touchdown.foot_y, inside = inside.touchdown.foot_y})");
  EXPECT_TRUE(r.flag("ok"));
  EXPECT_NEAR(r.num("foot_y"), 0.02, 1e-12);
  EXPECT_EQ(r.num("inside"), r.num("foot_y"));
}

TEST_F(HardeningTest, ACallbackErrorNamesTheFunctionTheUserCalled) {
  EXPECT_NE(error_of("hop.slip{}:step{y = 0.5, vx = 2.5, alpha = 0.4, "
                     "terrain = function(x) error('no ground here') end}")
                .find("slip:step: terrain function failed at x = "),
            std::string::npos);
}

TEST_F(HardeningTest, HelpWorksWhenTheScriptReplacesHop) {
  EXPECT_EQ(eval("hop = nil help() help('nosuch') return 1"), "1");
}

TEST_F(HardeningTest, BinaryChunksAreRefused) {
  const std::string refused = "binary (precompiled) chunks are refused";
  EXPECT_NE(error_of("load(string.dump(function() return 1 end), 'x', 'b')").find(refused),
            std::string::npos);
  // The default mode is text: a binary chunk loads as nothing, with the reason.
  EXPECT_EQ(eval("local f, e = load(string.dump(function() return 1 end)) "
                 "return tostring(f) .. ': ' .. e"),
            "nil: attempt to load a binary chunk (mode is 't')");
  EXPECT_EQ(eval("local f, e = load('return 2') return f()"), "2");
}

TEST_F(HardeningTest, ACaughtInterruptLeavesNoRequestBehind) {
  // The interrupt is raised as an error once, which clears the request: what the script does
  // after catching it (writing a file, say) runs normally.
  request_interrupt();
  Results r = results(R"(
    local ok, e = pcall(function() while true do end end)
    local tr = hop.trace{columns = {'t'}}
    tr:push{1}
    return {ok = ok, error = tostring(e), rows = #tr})");
  EXPECT_FALSE(r.flag("ok"));
  EXPECT_NE(r.str("error").find("interrupted"), std::string::npos);
  EXPECT_EQ(r.num("rows"), 1);
  EXPECT_FALSE(interrupt_requested());
}

TEST_F(HardeningTest, NumbersAtTheEdgesOfTheirRangeAreRefusedOrExact) {
  Results range = results(
      "local r = hop.range(-1e308, 1e308, 3) return {a = r[1], b = r[2], "
      "c = r[3]}");
  EXPECT_EQ(range.num("a"), -1e308);
  EXPECT_EQ(range.num("b"), 0);
  EXPECT_EQ(range.num("c"), 1e308);
  EXPECT_EQ(error_of("hop.knee_torque{trace = hop.trace{columns = {'t'}}, hop = 3e9}"),
            "test:1: hop.knee_torque: hop must be a whole number in [1, 1e6], got 3e9");
  EXPECT_EQ(error_of("hop.plot{trace = hop.trace{columns = {'t', 'y'}}, y = 'y', out = 'a.png', "
                     "width = 1e300}"),
            "test:1: hop.plot: width must be a whole number in [100, 10000], got 1e300");
  EXPECT_EQ(error_of("hop.leg{}:impact_loss{alpha = 0.3, l = 0.3, vx = 1e308, vy = -2}"),
            "test:1: leg:impact_loss: vx must be in (-1000, 1000), got 1e308");
  EXPECT_EQ(error_of("hop.leg{}:posture{alpha = 1e308, l = 0.3}"),
            "test:1: leg:posture: alpha must be in (-pi/2, pi/2), got 1e308");
  EXPECT_EQ(error_of("hop.leg{}:osc_torque{q = {0, 0, 0.9, -1.1}, qd = {0, 0, 0, 0}, "
                     "F = {0, 100}, g = 1e308}"),
            "test:1: leg:osc_torque: g must be in (0, 1000], got 1e308");
  EXPECT_EQ(eval("return hop.todeg(0/0) ~= hop.todeg(0/0)"), "true");  // NaN stays NaN
  // Random steps no leg could meet (max_height = 1e308 made infinite risers): the rule help()
  // shows is the rule applied.
  EXPECT_EQ(error_of("hop.terrain.random_steps{length = 10, width = 0.6, max_height = 50}"),
            "test:1: hop.terrain.random_steps: max_height must be in [0, 10], got 50");
  EXPECT_EQ(error_of("hop.terrain.random_steps{length = 1e7, width = 0.6, max_height = 0.05}"),
            "test:1: hop.terrain.random_steps: length must be in (0, 1e6], got 1e7");
  // A trace row every 1e-200 s never ended; 1e308 s recorded nothing between events.
  EXPECT_EQ(error_of("hop.slip{}:trajectory{y = 0.5, vx = 2.5, alpha = 0.4, dt = 1e-200}"),
            "test:1: slip:trajectory: dt must be in [1e-6, 1], got 1e-200");
  EXPECT_EQ(error_of("hop.slip{}:trajectory{y = 0.5, vx = 2.5, alpha = 0.4, dt = 1e308}"),
            "test:1: slip:trajectory: dt must be in [1e-6, 1], got 1e308");
  EXPECT_EQ(error_of("hop.slip{}:step{x = 1e300, y = 0.5, vx = 2.5, alpha = 0.4}"),
            "test:1: slip:step: x must be within +-1e6 m (the models' absolute coordinates), got "
            "1e300");
}

TEST_F(HardeningTest, TraceOptionsAndRowsTakeOnlyWhatTheyName) {
  Results units = results(
      "local tr = hop.trace{columns = {'t', 'y', 'speed'}, "
      "units = {speed = 'km/h'}} tr:csv('/dev/null') return {n = #tr}");
  EXPECT_EQ(units.num("n"), 0);
  EXPECT_EQ(error_of("hop.trace{columns = {'t'}, units = {y = 'm'}}"),
            "test:1: hop.trace: units must be keyed by the names t, got \"y\"");
  EXPECT_EQ(error_of("hop.trace{columns = {'t'}, data = {t = {1}, z = {2}}}"),
            "test:1: hop.trace: data must be keyed by the names t, got \"z\"");
  EXPECT_EQ(error_of("local tr = hop.trace{columns = {'t', 'y'}} tr:push{t = 1, y = 2, z = 3}"),
            "test:1: trace:push: row must be keyed by the trace's columns (t, y), got a column "
            "\"z\"");
  EXPECT_EQ(error_of("local tr = hop.trace{columns = {'t', 'y'}} tr:push{1, 2, t = 5}"),
            "test:1: trace:push: row must be a list of values or a table of named values, not "
            "both, got a mixed table");
}

}  // namespace
}  // namespace hoplab::lua
