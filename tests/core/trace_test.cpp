#include "hoplab/core/trace.hpp"

#include <gtest/gtest.h>

#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {

TEST(Trace, RowsKeepColumnsEqualLength) {
  Trace trace({"t", "y"});
  trace.push({0.0, 1.0});
  trace.push({0.1, 0.9});
  EXPECT_EQ(trace.row_count(), 2u);
  EXPECT_EQ(trace.column("y")[1], 0.9);
  EXPECT_EQ(trace.units()[0], "s");
  EXPECT_EQ(trace.units()[1], "m");
  EXPECT_THROW(trace.push({1.0}), InputError);  // missing column
  EXPECT_EQ(trace.row_count(), 2u);             // a rejected row leaves the trace as it was
  EXPECT_THROW(trace.column("nope"), InputError);
}

TEST(Trace, FromColumnsRejectsUnequalLengths) {
  EXPECT_THROW(Trace::from_columns({"a", "b"}, {{1, 2}, {1}}), InputError);
  Trace ok = Trace::from_columns({"a", "b"}, {{1, 2}, {3, 4}});
  EXPECT_EQ(ok.row_count(), 2u);
}

TEST(Trace, RejectsDuplicateAndEmptyNames) {
  EXPECT_THROW(Trace({"a", "a"}), InputError);
  EXPECT_THROW(Trace({}), InputError);
  EXPECT_THROW(Trace({""}), InputError);
  EXPECT_THROW(Trace({"a", "b"}, {"s"}), InputError);
}

}  // namespace
}  // namespace hoplab
