#include <gtest/gtest.h>
#include "lintel/core/plane.hpp"
TEST(Plane, Placeholder) { EXPECT_TRUE(true); }
