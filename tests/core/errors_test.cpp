#include "hoplab/core/errors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace hoplab {
namespace {

TEST(FormatNumber, WholeNumbersInFullOthersToSixSignificantDigits) {
  EXPECT_EQ(format_number(-5), "-5");
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(4000), "4000");
  EXPECT_EQ(format_number(1e-300), "1e-300");
  EXPECT_EQ(format_number(3e9), "3e9");
  EXPECT_EQ(format_number(1e7), "1e7");
  EXPECT_EQ(format_number(-2.5e-7), "-2.5e-7");
  // Issue 24: "no k in [399.9999999999999, 39999.99999999997]", "y = 0.4998327589704973".
  EXPECT_EQ(format_number(1.0 / 3.0), "0.333333");
  EXPECT_EQ(format_number(399.9999999999999), "400");
  EXPECT_EQ(format_number(39999.99999999997), "40000");
  EXPECT_EQ(format_number(0.4998327589704973), "0.499833");
  EXPECT_EQ(format_number(123456789), "123456789");
  EXPECT_EQ(format_number(1234567.5), "1234570");
  EXPECT_EQ(format_number(1e-4), "1e-4");
  EXPECT_EQ(format_number(9007199254740992.0), "9007199254740992");
  EXPECT_EQ(format_number(-0.000123456789), "-0.000123457");
  EXPECT_EQ(format_number(std::nan("")), "nan");
  EXPECT_EQ(format_number(-std::numeric_limits<double>::infinity()), "-inf");
  for (double v : {1e-300, 123456.0, -2.5e17, 3e9, 1e100, 0.25})  // six digits or fewer: exact
    EXPECT_EQ(std::strtod(format_number(v).c_str(), nullptr), v);
  for (double v : {123456.789, M_PI, -1.0 / 7, 6.02214076e23})  // rounded, to 5e-6 relative
    EXPECT_NEAR(std::strtod(format_number(v).c_str(), nullptr) / v, 1, 5e-6) << v;
}

TEST(FormatNumber, AngleRangesInRadiansAndDegrees) {
  EXPECT_EQ(format_angle_range(0.5 * M_PI / 180, M_PI / 4),
            "[0.00872665, 0.785398] rad ([0.5, 45] deg)");
}

TEST(InputError, NamesParameterRuleAndValue) {
  InputError error("k", "> 0", "-5");
  EXPECT_STREQ(error.what(), "k must be > 0, got -5");
  EXPECT_THROW(require_positive("k", 0.0), InputError);
  EXPECT_THROW(require_positive("k", std::nan("")), InputError);
  EXPECT_THROW(require_finite("p", INFINITY), InputError);
  EXPECT_EQ(require_nonnegative("p", 0.0), 0.0);
}

TEST(InputError, CutsALongValue) {
  const std::string long_value(1000, 'x');
  const std::string message = InputError("name", "short", long_value).what();
  EXPECT_LT(message.size(), 100u);
  EXPECT_NE(message.find("xxx..."), std::string::npos);
}

}  // namespace
}  // namespace hoplab
