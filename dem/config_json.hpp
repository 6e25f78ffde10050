// The JSON files of a run as text: config.json (the full effective configuration, which
// --resume and a campaign compare with their own), summary.json, timing.json and a pile's
// report; each is 2-space indented with a final newline, exactly as dem writes it. Callers that
// want to look inside parse the text with their own JSON library; dem's public headers name no
// JSON type (the objects are dem/detail/json_forms.hpp's, inside dem).
#pragma once

#include <string>
#include <string_view>

#include "dem/params.hpp"
#include "dem/silo_summary.hpp"

namespace anomdiff::dem {

[[nodiscard]] std::string config_json_text(const SiloConfig& config);
// Throws std::invalid_argument naming the missing or mistyped key ("config.json: silo.width:
// ..."), or saying that the text is not JSON.
[[nodiscard]] SiloConfig parse_config_json(std::string_view text);

[[nodiscard]] std::string summary_json_text(const SiloSummary& summary);
[[nodiscard]] std::string timing_json_text(const SiloTiming& timing);
[[nodiscard]] std::string pile_json_text(const PileSummary& pile);

}  // namespace anomdiff::dem
