// The parameter table machinery: validation from the rules, JSON out and back, nested and
// renamed fields, on a struct made for the test (not one of hoplab's).
#include "hoplab/core/parameter_table.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hoplab {
namespace {

enum class Shape { round, square };

struct Inner {
  double width = 2;
};

struct Probe {
  double mass = 1.5;
  std::optional<double> limit;
  int count = 3;
  Shape shape = Shape::square;
  Inner inner;
};

ParameterTable<Probe> probe_table() {
  ParameterTable<Probe> t = {
      number_field("mass", &Probe::mass, "kg", Rule::positive(), "a mass"),
      optional_field("limit", &Probe::limit, "N", Rule::closed(0, 10), "none", "a limit"),
      integer_field("count", &Probe::count, Rule::whole(1, 5), "a count"),
      choice_field("shape", &Probe::shape, {"round", "square"}, "a shape"),
  };
  t.push_back(renamed(nested_field(&Probe::inner, number_field("width", &Inner::width, "m",
                                                               Rule::positive(), "a width")),
                      "inner_width"));
  return t;
}

std::string error_of(const Probe& p, const std::string& prefix = "") {
  try {
    check_fields(probe_table(), p, prefix);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ParameterTable, EachRuleIsCheckedAndNamesTheField) {
  EXPECT_EQ(error_of(Probe{}), "no error");
  Probe p;
  p.mass = -1;
  EXPECT_EQ(error_of(p), "mass must be > 0, got -1");
  EXPECT_EQ(error_of(p, "body."), "body.mass must be > 0, got -1");
  p = {};
  p.limit = 11;
  EXPECT_EQ(error_of(p), "limit must be in [0, 10], got 11");
  p = {};
  p.count = 6;
  EXPECT_EQ(error_of(p), "count must be a whole number in [1, 5], got 6");
  p = {};
  p.inner.width = std::nan("");
  EXPECT_EQ(error_of(p), "inner_width must be finite and > 0, got nan");
  p = {};
  p.shape = static_cast<Shape>(7);  // an enum value no name stands for
  EXPECT_NE(error_of(p).find("shape must be"), std::string::npos);
}

TEST(ParameterTable, JsonCarriesEveryFieldThatIsSetAndReadsBack) {
  Probe p;
  p.mass = 2.25;
  p.shape = Shape::round;
  p.inner.width = 0.125;
  nlohmann::json j = nlohmann::json::object();
  add_fields_to_json(probe_table(), p, j);
  EXPECT_EQ(j.at("mass"), 2.25);
  EXPECT_EQ(j.at("count"), 3);
  EXPECT_EQ(j.at("shape"), "round");
  EXPECT_EQ(j.at("inner_width"), 0.125);
  EXPECT_FALSE(j.contains("limit"));  // unset optional: left out
  Probe back;
  back.limit = 4;  // left as it is: the JSON has no limit
  read_fields_from_json(probe_table(), j, back);
  EXPECT_EQ(back.mass, 2.25);
  EXPECT_EQ(back.shape, Shape::round);
  EXPECT_EQ(back.inner.width, 0.125);
  EXPECT_EQ(back.limit, 4);
  j["shape"] = "oval";
  EXPECT_THROW(read_fields_from_json(probe_table(), j, back), InputError);
  j.erase("mass");
  EXPECT_THROW(read_fields_from_json(probe_table(), j, back), nlohmann::json::exception);
}

TEST(ParameterTable, RequiredAndUnsetAreAttributesOfTheField) {
  const ParameterTable<Probe> t = probe_table();
  const ParameterField<Probe>* limit = find_field(t, "limit");
  ASSERT_NE(limit, nullptr);
  Probe p;
  EXPECT_FALSE(limit->is_set(p));
  limit->set(p, 5);
  EXPECT_TRUE(limit->is_set(p));
  limit->unset(p);
  EXPECT_FALSE(p.limit.has_value());
  EXPECT_FALSE(find_field(t, "mass")->required);
  EXPECT_TRUE(required(*find_field(t, "mass")).required);
  EXPECT_EQ(find_field(t, "nothing"), nullptr);
}

}  // namespace
}  // namespace hoplab
