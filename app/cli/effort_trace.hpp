#pragma once

// genu-cli session run --trace FILE (with --fast): per tick, the patient's effort as the
// controller estimates it beside the twin's scripted truth, projected alike, so that a researcher
// can check the estimate (docs/active-exercises.md, cli.md). And --patient-behaviour.

#include "app/cli/arguments.hpp"
#include "app/session/session_runner.hpp"

#include <optional>
#include <ostream>

namespace genu::cli {

// --patient-behaviour pushing|relaxed|helping|resisting|spasm[:N]; the default when absent.
std::optional<session::ScriptedPatient> patientBehaviourOption(const Arguments& args);

// The trace's header line, and one row for the tick the runner has just run.
void writeEffortTraceHeader(std::ostream& out);
void writeEffortTraceRow(std::ostream& out, const session::SessionRunner& runner);

} // namespace genu::cli
