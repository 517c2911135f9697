#include "hoplab/core/errors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace hoplab {
namespace {

TEST(FormatNumber, ShortestRoundTrip) {
  EXPECT_EQ(format_number(-5), "-5");
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(4000), "4000");
  EXPECT_EQ(format_number(1e-300), "1e-300");
  EXPECT_EQ(format_number(3e9), "3e9");
  EXPECT_EQ(format_number(1e7), "1e7");
  EXPECT_EQ(format_number(-2.5e-7), "-2.5e-7");
  EXPECT_EQ(format_number(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(format_number(std::nan("")), "nan");
  EXPECT_EQ(format_number(-std::numeric_limits<double>::infinity()), "-inf");
  for (double v : {1e-300, 123456.789, -2.5e17, M_PI, 3e9, 1e100})
    EXPECT_EQ(std::strtod(format_number(v).c_str(), nullptr), v);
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
