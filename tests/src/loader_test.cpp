#include <gtest/gtest.h>
TEST(Loader, Placeholder) { EXPECT_TRUE(true); }
