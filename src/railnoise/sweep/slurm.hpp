// SPDX-License-Identifier: GPL-3.0-or-later
// railnoise sweep STUDY --emit slurm-array: job scripts for clusters that prefer job arrays to
// MPI. sweep.slurm runs point $SLURM_ARRAY_TASK_ID (railnoise sweep STUDY --point I, one point
// per task, into the shared sweep folder); sweep_collect.slurm, submitted to start after the
// array, runs railnoise sweep STUDY again, which reuses every complete point (their records) and
// writes the tables (and reruns any point whose task failed).
#pragma once

#include <string>
#include <vector>

#include "railnoise/sweep/study.hpp"

namespace railnoise::sweep {

struct SlurmScripts {
  std::string array_script, collect_script;  // their text
  std::string submit;                        // the two sbatch commands
};

// exe: the railnoise executable; study_file and dir absolute. points: how many tasks.
SlurmScripts slurm_scripts(const Study& s, std::size_t points, const std::string& exe, const std::string& study_file,
                           const std::string& dir);
// Writes sweep.slurm and sweep_collect.slurm into dir (created) and returns their names.
std::vector<std::string> write_slurm_scripts(const SlurmScripts& scripts, const std::string& dir);

}  // namespace railnoise::sweep
