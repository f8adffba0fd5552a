// A rig's log as CSV (docs/identification.md, "CSV logs"): '#' comment lines, one optional
// "# map: ROLE=COLUMN, ..." line naming which of the file's columns is which signal, then a
// header row of "NAME [UNIT]" cells and one row of numbers per sample. The roles are t, force, x,
// theta (required) and x_dot, theta_dot (optional); units are converted to SI.
#pragma once

#include <string>

#include "src/identify/experiment_log.h"

namespace cartpole::identify {

// Throws cartpole::Error naming the file and line: no header, a cell without "[unit]", an unknown
// column or role, a unit the role does not take, a missing required role, a row with the wrong
// number of cells or a cell that is not a number. Not yet validated (validate_log()).
ExperimentLog read_csv_log(const std::string& path);

}  // namespace cartpole::identify
