#pragma once
// One parameter's value between TOML and its field, by its kind (core/param_table.h):
// the reader and the writer of scenario files do every key through these two.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <toml++/toml.h>

#include "param_table.h"

namespace sidestep {

// The one conversion of a TOML number (integer or float) to a double; n must be one.
double number_of(const toml::node& n);

// n into the field; "" on success, else what was expected ("expected a number").
// choices: the names of a choice field, in its enum's order.
std::string read_value(const toml::node& n, FieldRef field,
                       std::span<const std::string_view> choices = {});

// The TOML spelling of p's value ("0.01", "[1.0, 2.0]", "\"pair\""); nothing for an
// absent optional value. Numbers read back to the same double.
std::optional<std::string> toml_value(const Param& p, ConstFieldRef field);

// "\"ring\" or \"random\"", "\"a\", \"b\" or \"c\"".
std::string choice_list(std::span<const std::string_view> names);

}  // namespace sidestep
