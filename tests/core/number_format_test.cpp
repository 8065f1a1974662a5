// The page formatter: printf's rounding of the stored double, and any length.
#include "sistr/core/number_format.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sistr {
namespace {

TEST(NumberFormat, FixedRoundsTheStoredDoubleToTheGivenDecimals) {
    EXPECT_EQ(Fixed(3.14159, 2), "3.14");
    EXPECT_EQ(Fixed(2.5, 0), "2");  // round half to even, as printf
    EXPECT_EQ(Fixed(0.125, 2), "0.12");
    EXPECT_EQ(Fixed(-0.004, 2), "-0.00");
    EXPECT_EQ(Fixed(1e300, 1).size(), 303u);
    EXPECT_EQ(Fixed(std::nan(""), 3), "nan");
}

}  // namespace
}  // namespace sistr
