#include <gtest/gtest.h>
#include "core/safety_filter.h"
TEST(Filter, Placeholder) { EXPECT_TRUE(true); }
