// The potentially optimal rectangles of DIRECT (Jones et al. 1993, Lemma 2.3) on hand-worked point sets.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "amb/optim/direct_hull.hpp"

namespace {

std::vector<std::int32_t> chosen(const std::vector<double> &sizes, const std::vector<double> &values, double epsilon) {
    double best = values[0];
    for (double v : values) best = v < best ? v : best;
    std::vector<std::int32_t> hull(sizes.size()), out(sizes.size());
    const std::int32_t n = amb::potentially_optimal(sizes.data(), values.data(), static_cast<std::int32_t>(sizes.size()),
                                                    best, epsilon, hull.data(), out.data());
    out.resize(static_cast<std::size_t>(n));
    return out;
}

TEST(DirectHull, OnlyTheLargestWhenItIsAlsoTheBest) {
    // (3, 4) lies above the hull; (1, 5) and (2, 3) cannot beat (4, 1) at any positive rate.
    EXPECT_EQ(chosen({1, 2, 3, 4}, {5, 3, 4, 1}, 0.0), (std::vector<std::int32_t>{3}));
}

TEST(DirectHull, EveryVertexOfARisingHullAndCollinearPointsStay) {
    EXPECT_EQ(chosen({1, 2, 3}, {1, 2, 4}, 0.0), (std::vector<std::int32_t>{0, 1, 2}));
    EXPECT_EQ(chosen({1, 2, 3}, {1, 2, 3}, 0.0), (std::vector<std::int32_t>{0, 1, 2}));
    EXPECT_EQ(chosen({1, 2, 3, 4}, {1, 3, 2.9, 5}, 0.0), (std::vector<std::int32_t>{0, 2, 3}));
}

TEST(DirectHull, EpsilonDropsRectanglesThatCanOnlyImproveALittle) {
    // At the largest rate that keeps (1, 1) on the hull, 0.1, it promises 1 - 0.1 * 1 = 0.9: an improvement
    // of 10% on the best value, enough for epsilon 0.05 but not for 0.2.
    EXPECT_EQ(chosen({1, 2, 3}, {1, 1.1, 5}, 0.0), (std::vector<std::int32_t>{0, 1, 2}));
    EXPECT_EQ(chosen({1, 2, 3}, {1, 1.1, 5}, 0.05), (std::vector<std::int32_t>{0, 1, 2}));
    EXPECT_EQ(chosen({1, 2, 3}, {1, 1.1, 5}, 0.2), (std::vector<std::int32_t>{1, 2}));
}

}  // namespace
