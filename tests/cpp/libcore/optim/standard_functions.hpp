// standard_functions.hpp: the test functions of Dixon and Szego (1978) that Jones et al. (1993) and
// Gablonsky and Kelley (2001) report DIRECT and DIRECT-L on, with their domains and known global minima.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace amb::test {

struct StandardFunction {
    std::string name;
    double (*value)(const double *x, std::int32_t n);
    std::vector<double> lower, upper;
    double minimum;                 // the global minimum's value
    std::vector<double> minimiser;  // one point where it is reached
};

inline double branin(const double *x, std::int32_t) {
    const double pi = 3.14159265358979323846;
    const double a = x[1] - 5.1 / (4 * pi * pi) * x[0] * x[0] + 5 / pi * x[0] - 6;
    return a * a + 10 * (1 - 1 / (8 * pi)) * std::cos(x[0]) + 10;
}

template <int M>
double shekel(const double *x, std::int32_t) {
    static constexpr double a[10][4] = {{4, 4, 4, 4}, {1, 1, 1, 1}, {8, 8, 8, 8}, {6, 6, 6, 6}, {3, 7, 3, 7},
                                        {2, 9, 2, 9}, {5, 5, 3, 3}, {8, 1, 8, 1}, {6, 2, 6, 2}, {7, 3.6, 7, 3.6}};
    static constexpr double c[10] = {0.1, 0.2, 0.2, 0.4, 0.4, 0.6, 0.3, 0.7, 0.5, 0.5};
    double sum = 0;
    for (int i = 0; i < M; ++i) {
        double d = c[i];
        for (int j = 0; j < 4; ++j) d += (x[j] - a[i][j]) * (x[j] - a[i][j]);
        sum -= 1 / d;
    }
    return sum;
}

inline double hartman3(const double *x, std::int32_t) {
    static constexpr double alpha[4] = {1.0, 1.2, 3.0, 3.2};
    static constexpr double a[4][3] = {{3, 10, 30}, {0.1, 10, 35}, {3, 10, 30}, {0.1, 10, 35}};
    static constexpr double p[4][3] = {{0.3689, 0.1170, 0.2673}, {0.4699, 0.4387, 0.7470},
                                       {0.1091, 0.8732, 0.5547}, {0.03815, 0.5743, 0.8828}};
    double sum = 0;
    for (int i = 0; i < 4; ++i) {
        double e = 0;
        for (int j = 0; j < 3; ++j) e += a[i][j] * (x[j] - p[i][j]) * (x[j] - p[i][j]);
        sum -= alpha[i] * std::exp(-e);
    }
    return sum;
}

inline double hartman6(const double *x, std::int32_t) {
    static constexpr double alpha[4] = {1.0, 1.2, 3.0, 3.2};
    static constexpr double a[4][6] = {{10, 3, 17, 3.5, 1.7, 8}, {0.05, 10, 17, 0.1, 8, 14},
                                       {3, 3.5, 1.7, 10, 17, 8}, {17, 8, 0.05, 10, 0.1, 14}};
    static constexpr double p[4][6] = {{0.1312, 0.1696, 0.5569, 0.0124, 0.8283, 0.5886},
                                       {0.2329, 0.4135, 0.8307, 0.3736, 0.1004, 0.9991},
                                       {0.2348, 0.1451, 0.3522, 0.2883, 0.3047, 0.6650},
                                       {0.4047, 0.8828, 0.8732, 0.5743, 0.1091, 0.0381}};
    double sum = 0;
    for (int i = 0; i < 4; ++i) {
        double e = 0;
        for (int j = 0; j < 6; ++j) e += a[i][j] * (x[j] - p[i][j]) * (x[j] - p[i][j]);
        sum -= alpha[i] * std::exp(-e);
    }
    return sum;
}

inline double goldstein_price(const double *x, std::int32_t) {
    const double a = x[0] + x[1] + 1, b = 2 * x[0] - 3 * x[1];
    return (1 + a * a * (19 - 14 * x[0] + 3 * x[0] * x[0] - 14 * x[1] + 6 * x[0] * x[1] + 3 * x[1] * x[1])) *
           (30 + b * b * (18 - 32 * x[0] + 12 * x[0] * x[0] + 48 * x[1] - 36 * x[0] * x[1] + 27 * x[1] * x[1]));
}

inline std::vector<StandardFunction> standard_functions() {
    const double pi = 3.14159265358979323846;
    return {
        {"Branin", branin, {-5, 0}, {10, 15}, 0.397887357729739, {pi, 2.275}},
        {"GoldsteinPrice", goldstein_price, {-2, -2}, {2, 2}, 3.0, {0, -1}},
        {"Shekel5", shekel<5>, {0, 0, 0, 0}, {10, 10, 10, 10}, -10.1531996790582, {4.00004, 4.00013, 4.00004, 4.00013}},
        {"Shekel7", shekel<7>, {0, 0, 0, 0}, {10, 10, 10, 10}, -10.4029405668187, {4.00057, 4.00069, 3.99949, 3.99961}},
        {"Shekel10", shekel<10>, {0, 0, 0, 0}, {10, 10, 10, 10}, -10.5364098166920, {4.00075, 4.00059, 3.99966, 3.99951}},
        {"Hartman3", hartman3, {0, 0, 0}, {1, 1, 1}, -3.86278214782076, {0.114614, 0.555649, 0.852547}},
        {"Hartman6", hartman6, {0, 0, 0, 0, 0, 0}, {1, 1, 1, 1, 1, 1}, -3.32236801141551,
         {0.20169, 0.150011, 0.476874, 0.275332, 0.311652, 0.6573}},
    };
}

}  // namespace amb::test
