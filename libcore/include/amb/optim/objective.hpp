// objective.hpp: a function to minimise, as the optimisers of libcore call it (no allocation, no
// virtual call): a plain function pointer and the caller's pointer, or any callable seen through one.
#pragma once

#include <cstdint>

#include "amb/optim.h"

namespace amb {

struct Objective {
    amb_objective function = nullptr;
    void *user = nullptr;

    double operator()(const double *x, std::int32_t dimensions) const { return function(x, dimensions, user); }

    // A view of callable (double(const double *, std::int32_t)), which must outlive the view.
    template <class F>
    static Objective of(F &callable) {
        return {[](const double *x, std::int32_t dimensions, void *user) {
                    return (*static_cast<F *>(user))(x, dimensions);
                },
                &callable};
    }
};

}  // namespace amb
