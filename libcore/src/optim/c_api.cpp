// c_api.cpp: the C entry points of the optim module, forwarding to amb::DirectL.
#include "amb/core/component.hpp"
#include "amb/optim/direct_l.hpp"

extern "C" {

int amb_direct_check_config(const amb_direct_config *config, char *text, size_t text_bytes) {
    return amb::check_component_config<amb::DirectL>(config, text, text_bytes);
}

size_t amb_direct_bytes_required(const amb_direct_config *config) {
    return amb::component_bytes_required<amb_direct>(config);
}

int amb_direct_init(void *memory, size_t bytes, const amb_direct_config *config, amb_direct **out) {
    return amb::create_component<amb_direct>(memory, bytes, config, out);
}

const char *amb_direct_last_error(const amb_direct *direct) { return direct ? direct->last_error() : "direct is NULL"; }

int amb_direct_minimise(amb_direct *direct, amb_objective objective, void *user, int32_t dimensions,
                        const double *lower, const double *upper, const amb_direct_options *options,
                        double *x_best, amb_direct_result *result) {
    if (!direct || !options || !result) return AMB_E_INVALID_ARGUMENT;
    return direct->minimise(amb::Objective{objective, user}, dimensions, lower, upper, *options, x_best, *result);
}

}  // extern "C"
