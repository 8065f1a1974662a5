// The smoke fluctuation's normal draws (library_normal.hpp) against the standard library's: the
// same values bit for bit, zero's sign included, so no recording changes with the switch.
#include "library_normal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

namespace sistr::sensor {
namespace {

TEST(LibraryNormal, DrawsWhatStdNormalDistributionDraws) {
    for (const std::uint64_t seed : {1u, 2u, 41u, 20261219u}) {
        std::mt19937_64 ours_rng(seed), library_rng(seed);
        std::normal_distribution<double> library(0.0, 1.0);
        // A fresh distribution every few draws too, as each beam's profile makes one.
        for (int beam = 0; beam < 400; ++beam) {
            LibraryNormal ours;
            std::normal_distribution<double> fresh(0.0, 1.0);
            for (int cell = 0; cell < 301 + beam % 7; ++cell) {
                const double a = ours(ours_rng), b = fresh(library_rng);
                ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0)
                    << seed << " " << beam << " " << cell << ": " << a << " " << b;
            }
        }
        // And one long run of the same two: the engines stayed in step throughout.
        LibraryNormal ours;
        for (int i = 0; i < 200000; ++i)
            ASSERT_EQ(ours(ours_rng), library(library_rng)) << seed << " " << i;
        EXPECT_EQ(ours_rng(), library_rng());
    }
}

}  // namespace
}  // namespace sistr::sensor
