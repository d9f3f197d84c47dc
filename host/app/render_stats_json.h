// render_stats_json.h — --stats-json: a render's statistics as JSON, in the schema of
// docs/stats-schema.md (schema "eclair-render-stats", version kRenderStatsVersion).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "app/render_report.h"

namespace eclair {

inline constexpr int kRenderStatsVersion = 1;

nlohmann::ordered_json renderStatsJson(const RenderReport& report);

// Writes the statistics to `path` atomically (temporary file and rename), or to stdout for "-".
void writeRenderStats(const std::string& path, const nlohmann::ordered_json& stats);

}  // namespace eclair
