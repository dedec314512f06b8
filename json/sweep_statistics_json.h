// A sweep's paired tests as runs.json reports them (`curio sweep` and
// curio-server's experiments write the same document).
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "core/report/sweep_statistics.h"

namespace curio::json {

nlohmann::json statistics_json(const std::vector<MetricStatistics>& statistics);

}  // namespace curio::json
