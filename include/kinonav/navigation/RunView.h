#pragma once
/// \file
/// The viewer's data for one closed-loop run (`kinonav simulate`): the known map's costmap, what
/// the true world adds or removes, the moving obstacles over time, every adopted global plan, the
/// executed states, the per-cycle compute and clearance, the events and the outcome. A run that
/// collided, timed out or never had a plan is a view like any other, marked with its outcome.

#include "kinonav/navigation/ScenarioRunner.h"

#include <string>

namespace kinonav {

/// {"kind": "run", "title", "outcome": {...}, "map", "robot", "executed", "plans", "cycles",
///  "period_s", "world": {"added", "removed"}, "moving", "start", "goals", "collisions", "events",
///  "summary"} as JSON text. \p summaryJson: run.json's object (or empty).
std::string runViewJson(const ScenarioRun& run, const std::string& title, const std::string& summaryJson = "");

}  // namespace kinonav
