// DIRECT-L (Gablonsky and Kelley 2001) on the standard test functions against their known minima, and
// the component's rules: capacity, stopping, bad input, determinism, no allocation per search.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "amb/amb.h"
#include "amb/optim/direct_l.hpp"
#include "standard_functions.hpp"

namespace {

using amb::test::StandardFunction;

struct FreeMemory {
    void operator()(void *p) const { std::free(p); }
};

struct Direct {
    explicit Direct(int dimensions, int rectangles) {
        const amb_direct_config config{dimensions, rectangles};
        const std::size_t bytes = amb_direct_bytes_required(&config);
        memory.reset(std::aligned_alloc(AMB_ALIGNMENT, (bytes + AMB_ALIGNMENT - 1) / AMB_ALIGNMENT * AMB_ALIGNMENT));
        status = amb_direct_init(memory.get(), bytes, &config, &handle);
    }
    std::unique_ptr<void, FreeMemory> memory;
    amb_direct *handle = nullptr;
    int status = AMB_E_STATE;
};

double call(const double *x, int32_t n, void *user) { return static_cast<const StandardFunction *>(user)->value(x, n); }

amb_direct_options until(double stop_value, int max_evaluations) {
    return {max_evaluations, stop_value, 0.0, 0.0};
}

// Gablonsky and Kelley's criterion: a relative error of the value below 0.01 %.
double target_of(const StandardFunction &f) { return f.minimum + 1e-4 * std::fabs(f.minimum); }

TEST(DirectL, TheStandardFunctionsHaveTheirKnownMinima) {
    // The table itself is checked: each listed minimiser reaches the listed minimum.
    for (const StandardFunction &f : amb::test::standard_functions())
        EXPECT_NEAR(f.value(f.minimiser.data(), static_cast<int32_t>(f.minimiser.size())), f.minimum,
                    2e-5 * std::fabs(f.minimum))
            << f.name;
}

TEST(DirectL, ReachesTheGlobalMinimumOfEachStandardFunctionWithinTheBudget) {
    Direct direct(AMB_DIRECT_MAX_DIMENSIONS, 20000);
    ASSERT_EQ(direct.status, AMB_OK);
    for (const StandardFunction &f : amb::test::standard_functions()) {
        const int32_t n = static_cast<int32_t>(f.lower.size());
        std::vector<double> x(static_cast<std::size_t>(n));
        amb_direct_result result{};
        const amb_direct_options options = until(target_of(f), 2000);
        ASSERT_EQ(amb_direct_minimise(direct.handle, call, const_cast<StandardFunction *>(&f), n, f.lower.data(),
                                      f.upper.data(), &options, x.data(), &result),
                  AMB_OK)
            << f.name << ": " << amb_direct_last_error(direct.handle);
        EXPECT_EQ(result.stopped_by, AMB_DIRECT_STOPPED_VALUE) << f.name << " used " << result.evaluations;
        EXPECT_LE(result.best_value, target_of(f)) << f.name;
        EXPECT_DOUBLE_EQ(f.value(x.data(), n), result.best_value) << f.name;
        // A value at every rectangle's centre; the samples of the division under way when the search stopped
        // have none yet.
        EXPECT_LE(result.rectangles, result.evaluations) << f.name;
        EXPECT_GE(result.rectangles, result.evaluations - 2 * n) << f.name;
        for (int32_t i = 0; i < n; ++i) {
            EXPECT_GE(x[i], f.lower[i]);
            EXPECT_LE(x[i], f.upper[i]);
        }
        std::printf("%-16s %5d evaluations, %4d iterations, f = %.8g (minimum %.8g)\n", f.name.c_str(),
                    result.evaluations, result.iterations, result.best_value, f.minimum);
    }
}

TEST(DirectL, FindsTheMinimiserOfASmoothBowlToTheRequestedSide) {
    // f = sum (x_i - a_i)^2 with a deliberately off the sampling grid; min_side 1e-4 of a side of 2.
    struct Bowl {
        double operator()(const double *x, int32_t n) const {
            double s = 0;
            for (int32_t i = 0; i < n; ++i) s += (x[i] - centre[i]) * (x[i] - centre[i]);
            return s;
        }
        double centre[3] = {0.1234, -0.777, 0.5};
    } bowl;
    Direct direct(3, 50000);
    ASSERT_EQ(direct.status, AMB_OK);
    const double lower[3] = {-1, -1, -1}, upper[3] = {1, 1, 1};
    const amb_direct_options options{50000, -INFINITY, 1e-4, 0.0};
    double x[3];
    amb_direct_result result{};
    ASSERT_EQ(direct.handle->minimise(amb::Objective::of(bowl), 3, lower, upper, options, x, result), AMB_OK);
    EXPECT_EQ(result.stopped_by, AMB_DIRECT_STOPPED_SIDE);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(x[i], bowl.centre[i], 2.0 * 1e-4);
}

TEST(DirectL, SpendsExactlyTheEvaluationsItIsGiven) {
    Direct direct(6, 20000);
    const StandardFunction f = amb::test::standard_functions().back();  // Hartman 6
    std::vector<double> x(6);
    amb_direct_result result{};
    for (int budget : {1, 2, 13, 100, 777}) {
        const amb_direct_options options = until(-INFINITY, budget);
        ASSERT_EQ(amb_direct_minimise(direct.handle, call, const_cast<StandardFunction *>(&f), 6, f.lower.data(),
                                      f.upper.data(), &options, x.data(), &result),
                  AMB_OK);
        EXPECT_EQ(result.evaluations, budget);
        EXPECT_EQ(result.stopped_by, AMB_DIRECT_STOPPED_EVALUATIONS);
    }
}

TEST(DirectL, RunningOutOfRectanglesIsACapacityErrorWithTheBestPointSoFar) {
    Direct direct(4, 50);
    const StandardFunction f = amb::test::standard_functions()[2];  // Shekel 5
    std::vector<double> x(4);
    amb_direct_result result{};
    const amb_direct_options options = until(-INFINITY, 100000);
    EXPECT_EQ(amb_direct_minimise(direct.handle, call, const_cast<StandardFunction *>(&f), 4, f.lower.data(),
                                  f.upper.data(), &options, x.data(), &result),
              AMB_E_CAPACITY);
    EXPECT_EQ(result.stopped_by, AMB_DIRECT_STOPPED_CAPACITY);
    EXPECT_LE(result.rectangles, 50);
    EXPECT_GT(result.rectangles, 50 - 2 * 4 - 1);  // it stopped only when a division no longer fitted
    EXPECT_DOUBLE_EQ(f.value(x.data(), 4), result.best_value);
    EXPECT_NE(std::string(amb_direct_last_error(direct.handle)).find("max_rectangles 50"), std::string::npos);
}

TEST(DirectL, TheSameSearchGivesTheSameAnswer) {
    Direct direct(3, 5000);
    const StandardFunction f = amb::test::standard_functions()[5];  // Hartman 3
    std::vector<double> a(3), b(3);
    amb_direct_result ra{}, rb{};
    const amb_direct_options options = until(-INFINITY, 300);
    auto *user = const_cast<StandardFunction *>(&f);
    ASSERT_EQ(amb_direct_minimise(direct.handle, call, user, 3, f.lower.data(), f.upper.data(), &options, a.data(), &ra), AMB_OK);
    ASSERT_EQ(amb_direct_minimise(direct.handle, call, user, 3, f.lower.data(), f.upper.data(), &options, b.data(), &rb), AMB_OK);
    EXPECT_EQ(a, b);
    EXPECT_EQ(ra.best_value, rb.best_value);
    EXPECT_EQ(ra.iterations, rb.iterations);
}

TEST(DirectL, EpsilonSlowsTheLocalRefinementButStillConverges) {
    Direct direct(2, 20000);
    const StandardFunction f = amb::test::standard_functions()[0];  // Branin
    std::vector<double> x(2);
    amb_direct_result plain{}, careful{};
    auto *user = const_cast<StandardFunction *>(&f);
    amb_direct_options options = until(target_of(f), 5000);
    ASSERT_EQ(amb_direct_minimise(direct.handle, call, user, 2, f.lower.data(), f.upper.data(), &options, x.data(), &plain), AMB_OK);
    options.epsilon = 1e-4;
    ASSERT_EQ(amb_direct_minimise(direct.handle, call, user, 2, f.lower.data(), f.upper.data(), &options, x.data(), &careful), AMB_OK);
    EXPECT_EQ(careful.stopped_by, AMB_DIRECT_STOPPED_VALUE);
    EXPECT_GE(careful.evaluations, plain.evaluations);
}

double not_finite_after_ten(const double *, int32_t, void *user) {
    int &calls = *static_cast<int *>(user);
    return ++calls > 10 ? NAN : 1.0 / calls;
}

TEST(DirectL, RefusesBadInputWithReasons) {
    char why[AMB_ERROR_TEXT_BYTES];
    amb_direct_config bad{0, 10};
    EXPECT_EQ(amb_direct_check_config(&bad, why, sizeof why), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(why).find("max_dimensions"), std::string::npos);
    EXPECT_EQ(amb_direct_bytes_required(&bad), 0u);
    bad = {2, 0};
    EXPECT_EQ(amb_direct_check_config(&bad, why, sizeof why), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(why).find("max_rectangles"), std::string::npos);

    Direct direct(2, 100);
    const StandardFunction f = amb::test::standard_functions()[0];
    auto *user = const_cast<StandardFunction *>(&f);
    double x[3];
    amb_direct_result result{};
    amb_direct_options options = until(-INFINITY, 50);
    const double lower[3] = {0, 1, 0}, upper[3] = {1, 1, 1};
    EXPECT_EQ(amb_direct_minimise(direct.handle, call, user, 2, lower, upper, &options, x, &result), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(amb_direct_last_error(direct.handle)).find("dimension 1"), std::string::npos);
    EXPECT_EQ(amb_direct_minimise(direct.handle, call, user, 3, lower, upper, &options, x, &result), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(amb_direct_last_error(direct.handle)).find("max_dimensions 2"), std::string::npos);
    options.max_evaluations = 0;
    EXPECT_EQ(amb_direct_minimise(direct.handle, call, user, 2, f.lower.data(), f.upper.data(), &options, x, &result),
              AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(amb_direct_last_error(direct.handle)).find("max_evaluations"), std::string::npos);

    int calls = 0;
    options = until(-INFINITY, 50);
    EXPECT_EQ(amb_direct_minimise(direct.handle, not_finite_after_ten, &calls, 2, f.lower.data(), f.upper.data(), &options,
                                  x, &result),
              AMB_E_INVALID_ARGUMENT);
    EXPECT_EQ(result.evaluations, 11);
    EXPECT_DOUBLE_EQ(result.best_value, 0.1);
    EXPECT_NE(std::string(amb_direct_last_error(direct.handle)).find("not finite at evaluation 11"), std::string::npos);
}

TEST(DirectL, MakesNoAllocationWhileSearching) {
    Direct direct(6, 4000);
    const std::vector<StandardFunction> functions = amb::test::standard_functions();
    std::vector<double> x(6);
    amb_direct_result result{};
    const amb_direct_options options = until(-INFINITY, 1500);
    amb::test::CountAllocations scope;
    for (int round = 0; round < 20; ++round)
        for (const StandardFunction &f : functions)
            amb_direct_minimise(direct.handle, call, const_cast<StandardFunction *>(&f),
                                static_cast<int32_t>(f.lower.size()), f.lower.data(), f.upper.data(), &options, x.data(),
                                &result);
    EXPECT_EQ(scope.count(), 0u);
}

}  // namespace
