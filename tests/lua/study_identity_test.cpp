// What a checkpoint records of the Lua code behind a study's cells (lua/value_identity.hpp,
// issue 27 item 2): a rerun whose function reads other globals (params), calls a helper that
// does, closes over another planner, or sweeps another Lua terrain is refused, naming the
// difference, instead of resuming the other study's cells; moving the function in its file is
// not a difference; what hoplab cannot compare (a C function it does not know, a userdata that
// is no hoplab object) resumes only with resume = "trust", which the sidecar records.
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "lua_fixture.hpp"

namespace hoplab::lua {
namespace {

class StudyIdentityTest : public LuaTest {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/hoplab-identity-XXXXXX";
    dir_ = mkdtemp(pattern);
    journal_ = (dir_ / "s.ckpt").string();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  // hop.map{n = 6, checkpoint = <journal>, <rest>}
  std::string map_call(const std::string& rest) const {
    return "hop.map{n = 6, checkpoint = '" + journal_ + "', " + rest + "}";
  }
  // Expects the refusal of a journal written for another study, naming `difference`.
  void expect_refused(const std::string& chunk, const std::string& difference) {
    const std::string error = error_of(chunk);
    EXPECT_NE(error.find("checkpoint must be a checkpoint of this study (or a new file), got \"" +
                         journal_ + "\" (written for another study, " + difference),
              std::string::npos)
        << error;
  }

  std::filesystem::path dir_;
  std::string journal_;
};

TEST_F(StudyIdentityTest, AFunctionReadingParamsIsAnotherStudyWithOtherParams) {
  const std::string call = map_call("fn = function(i) return {v = i * params.mul} end");
  Results first =
      results("params = {mul = 1} local tr = " + call + " return {v6 = tr:column('v')[6]}");
  EXPECT_EQ(first.num("v6"), 6);
  expect_refused("params = {mul = 3} return " + call,
                 "/study/fn/globals/params/mul: 1 in the file, 3 here");
  Results same =
      results("params = {mul = 1} local tr = " + call + " return {v6 = tr:column('v')[6]}");
  EXPECT_EQ(same.num("v6"), 6);
  // 1.0 (a float, as arithmetic or --set may give it) is the same value as 1.
  Results again =
      results("params = {mul = 1.0} local tr = " + call + " return {v6 = tr:column('v')[6]}");
  EXPECT_EQ(again.num("v6"), 6);
}

TEST_F(StudyIdentityTest, AHelperFunctionsGlobalsArePartOfTheStudy) {
  const std::string helper = "function cell(i) return {v = i * params.mul} end ";
  const std::string call = map_call("fn = function(i) return cell(i) end");
  EXPECT_EQ(eval("params = {mul = 1} " + helper + "return #" + call), "6");
  expect_refused("params = {mul = 3} " + helper + "return " + call,
                 "/study/fn/globals/cell/globals/params/mul: 1 in the file, 3 here");
  // Another helper body is another study too.
  expect_refused(
      "params = {mul = 1} function cell(i) return {v = i * params.mul + 1} end return " + call,
      "/study/fn/globals/cell/code");
}

TEST_F(StudyIdentityTest, OtherCodeIsAnotherStudyButMovingTheFunctionIsNot) {
  const std::string call = map_call("fn = function(i) calls = calls + 1 return {v = i * 2} end");
  EXPECT_EQ(eval("calls = 0 return #" + call), "6");
  EXPECT_EQ(eval("\n\n\n-- the function three lines further down\ncalls = 0 local tr = " + call +
                 " return calls"),
            "0");
  expect_refused(
      "calls = 0 return " + map_call("fn = function(i) calls = calls + 1 return {v = i * 3} end"),
      "/study/fn/code");
}

// One table reached by several keys is followed once, at the first key in their order: a table
// built in another order (Lua's traversal order with it) is the same study.
TEST_F(StudyIdentityTest, ATableBuiltInAnotherOrderIsTheSameStudy) {
  const std::string call =
      map_call("fn = function(i) calls = calls + 1 return {v = i * cfg.a.k} end");
  const std::string names = "'a', 'b', 'c', 'd', 'e', 'f', 'g', 'h', 'i', 'j', 'k', 'l', 'm'";
  auto build = [&](bool reversed) {
    return "calls = 0 local shared = {k = 2} cfg = {} local names = {" + names +
           "} for n = 1, #names do cfg[names[" + (reversed ? "#names + 1 - n" : "n") +
           "]] = shared end ";
  };
  EXPECT_EQ(eval(build(false) + "local tr = " + call + " return calls"), "6");
  EXPECT_EQ(eval(build(true) + "local tr = " + call + " return calls"), "0");
}

// What a table inherits through its metatable (__index) is part of it; globals read through _G
// by computed names cannot be listed, so such a study resumes only on trust.
TEST_F(StudyIdentityTest, MetatablesCountAndComputedGlobalNamesNeedTrust) {
  const std::string call = map_call("fn = function(i) return {v = i * cfg.mul} end");
  const std::string cfg = "cfg = setmetatable({}, {__index = {mul = ";
  EXPECT_EQ(eval(cfg + "1}}) return #" + call), "6");
  expect_refused(cfg + "3}}) return " + call,
                 "/study/fn/globals/cfg/(metatable)/__index/mul: 1 in the file, 3 here");
  std::filesystem::remove(journal_);
  const std::string computed = map_call("fn = function(i) return {v = i * _G['m' .. 'ul']} end");
  EXPECT_EQ(eval("mul = 1 return #" + computed), "6");
  const std::string error = error_of("mul = 1 return " + computed);
  EXPECT_NE(error.find("a function that reads globals by computed names"), std::string::npos)
      << error;
}

TEST_F(StudyIdentityTest, ACapturedPlannerIsRecordedWithItsOptions) {
  const std::string call = map_call(
      "fn = function(i) return {a = planner:plan{apex = {y = 0.5, vx = 2.5}, target = {y = 0.5}}"
      ".alpha} end");
  const std::string model = "local planner = hop.deadbeat{model = hop.slip{}, alpha_max = ";
  EXPECT_EQ(eval(model + "0.6} return #" + call), "6");
  expect_refused(model + "0.7} return " + call, "/study/fn/upvalues/planner/planner/alpha_max");
}

TEST_F(StudyIdentityTest, ASweepOnALuaTerrainIsAnotherStudyWithAnotherHeight) {
  const std::string call =
      "hop.sweep{model = hop.slip{}, alpha = {0.3, 0.32, 0.34}, E = 35, basins = false, "
      "checkpoint = '" +
      journal_ + "', terrain = function(x) return h end}";
  EXPECT_EQ(eval("h = 0 return #" + call), "3");
  expect_refused("h = 0.03 return " + call, "/study/terrain/globals/h: 0 in the file, 0.03 here");
}

TEST_F(StudyIdentityTest, WhatCannotBeComparedResumesOnlyOnTrust) {
  const std::string body = "fn = function(i) calls = calls + 1 local _ = out return {v = i} end";
  const std::string sidecar = (dir_ / "t.csv.json").string();
  EXPECT_EQ(eval("out = io.stdout calls = 0 return #" + map_call(body)), "6");
  const std::string error = error_of("out = io.stdout calls = 0 return " + map_call(body));
  EXPECT_NE(error.find("/study/fn/globals/out: a userdata that is no hoplab object"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("resume = \"trust\""), std::string::npos) << error;
  Results trusted =
      results("out = io.stdout calls = 0 local tr = " + map_call(body + ", resume = 'trust'") +
              " tr:csv('" + (dir_ / "t.csv").string() + "') return {calls = calls}");
  EXPECT_EQ(trusted.num("calls"), 0);
  std::ifstream in(sidecar);
  const nlohmann::json meta = nlohmann::json::parse(in, nullptr, false);
  ASSERT_FALSE(meta.is_discarded()) << "no sidecar " << sidecar;
  EXPECT_EQ(meta.value("resume", ""), "trust") << meta.dump();
  EXPECT_EQ(meta["resumed_unverified"].dump(),
            "[\"/study/fn/globals/out: a userdata that is no hoplab object\"]");
  // A standard library function is known by its name: no trust needed.
  std::filesystem::remove(journal_);
  const std::string known =
      map_call("fn = function(i) local _ = require return {v = tonumber(fmt('%d', i))} end");
  EXPECT_EQ(eval("local fmt = string.format return #" + known), "6");
  EXPECT_EQ(eval("local fmt = string.format return #" + known), "6");
}

// hop.viability's traces record a resume on trust too (its terrain reads a userdata).
TEST_F(StudyIdentityTest, AViabilityStudyResumedOnTrustSaysSoInItsTraces) {
  const std::string call =
      "hop.viability{model = hop.slip{}, state = {s = hop.range(0.6, 0.9, 4)}, E = 35, "
      "action = {alpha = hop.range(0.3, 0.5, 3)}, checkpoint = '" +
      journal_ + "', terrain = function(x) local _ = out return 0 end";
  EXPECT_NE(eval("out = io.stdout return " + call + "}.viable_pairs"), "");
  EXPECT_NE(error_of("out = io.stdout return " + call + "}").find("resume = \"trust\""),
            std::string::npos);
  const std::string csv = (dir_ / "v.csv").string();
  EXPECT_EQ(eval("out = io.stdout local v = " + call + ", resume = 'trust'} return v.states:csv('" +
                 csv + "')"),
            csv);
  std::ifstream in(csv + ".json");
  const nlohmann::json meta = nlohmann::json::parse(in, nullptr, false);
  ASSERT_FALSE(meta.is_discarded());
  EXPECT_EQ(meta.value("resume", ""), "trust") << meta.dump();
}

TEST_F(StudyIdentityTest, AnUnknownCFunctionIsNotCompared) {
  const std::string call = map_call("fn = function(i) return {v = i + next_value()} end");
  const std::string wrap =
      "next_value = coroutine.wrap(function() while true do "
      "coroutine.yield(0) end end) ";
  EXPECT_EQ(eval(wrap + "return #" + call), "6");
  EXPECT_NE(error_of(wrap + "return " + call).find("/study/fn/globals/next_value: a C function"),
            std::string::npos)
      << error_of(wrap + "return " + call);
}

}  // namespace
}  // namespace hoplab::lua
