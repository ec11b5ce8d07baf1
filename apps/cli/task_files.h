#pragma once

#include <string>

#include "mpm/lattice/lattice.h"
#include "mpm/tasks/task_set.h"

namespace mpm::cli {

/// A task set (.json) or one of the source paper's task files (.scen, by extension). The
/// paper's cost column is kept as the optimum only for its 2-link files, where it was one.
/// Throws TaskFileError naming the file for a folder or an empty file too.
TaskSet loadTasks(const std::string& path);

/// Throws TaskFileError naming the file, the task and the joint unless every start and goal
/// configuration of `set` lies on `lattice` (within its joints' index ranges). Call it after
/// requireCompatible, which checks the joint count and the units.
void requireOnLattice(const TaskSet& set, const Lattice& lattice, const std::string& name);

}  // namespace mpm::cli
