// toml_value_kind.hpp: what a TOML value is, in the words of the readers' messages ("must be a number,
// got a string").
#pragma once

#include <toml++/toml.h>

namespace amb::host {

inline const char *toml_value_kind(const toml::node &node) {
    switch (node.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    default: return "a date or time";
    }
}

}  // namespace amb::host
