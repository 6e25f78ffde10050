// The full effective configuration as JSON: written into every output directory (config.json)
// and read back by --resume, which must continue with exactly the same settings.
#pragma once

#include <nlohmann/json.hpp>

#include "dem/params.hpp"

namespace anomdiff::dem {

[[nodiscard]] nlohmann::json to_json(const SiloConfig& c);
// Throws std::invalid_argument naming the missing or mistyped key.
[[nodiscard]] SiloConfig config_from_json(const nlohmann::json& j);

}  // namespace anomdiff::dem
