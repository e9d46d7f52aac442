#pragma once
// The run summary as a one-screen table for people (its JSON: core/summary_json.h).
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/metrics.h"

namespace sidestep::app {

void print_summary(std::FILE* to, const Summary& s);

// Flight time saved by opinions, per aircraft and on average, as a short table.
void print_comparison(std::FILE* to, const Summary& filter_only, const Summary& with_opinion);

// Write JSON to a path ("-": stdout) through a temporary file; "" or an error.
std::string write_json(const std::string& path, const nlohmann::json& j);

}  // namespace sidestep::app
