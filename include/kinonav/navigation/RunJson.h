#pragma once
/// \file
/// run.json's content for a closed-loop run, as `kinonav simulate` writes it and the Python module returns it.

#include "kinonav/navigation/ScenarioRunner.h"

#include <string>

namespace kinonav {

/// run.json (two-space indented JSON text, no trailing newline): the outcome, per-goal times,
/// timing summaries, every cycle, adopted plans and events; \p scenarioPath is recorded as given.
std::string runJson(const ScenarioRun& run, const std::string& scenarioPath);

}  // namespace kinonav
