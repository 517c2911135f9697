#include <gtest/gtest.h>
TEST(Slip, Builds) {}
