// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/sweep/slurm.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "railnoise/core/error.hpp"
#include "railnoise/output/results.hpp"

namespace railnoise::sweep {

namespace {

// A word for the shell: single-quoted, with ' written as '\''.
std::string shell_word(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

SlurmScripts slurm_scripts(const Study& s, std::size_t points, const std::string& exe, const std::string& study_file,
                           const std::string& dir) {
  const std::string job = "railnoise-" + s.name;
  SlurmScripts out;
  out.array_script = fmt::format(
      "#!/bin/bash\n"
      "# railnoise sweep {0}: one point per array task ({1} points). Submit with sweep_collect.slurm after it:\n"
      "#   jid=$(sbatch --parsable sweep.slurm) && sbatch --dependency=afterany:$jid sweep_collect.slurm\n"
      "#SBATCH --job-name={2}\n"
      "#SBATCH --array=1-{1}\n"
      "#SBATCH --ntasks=1\n"
      "#SBATCH --cpus-per-task=1\n"
      "#SBATCH --output={3}/slurm-%A_%a.out\n"
      "set -euo pipefail\n"
      "exec {4} sweep {5} --out {6} --point \"${{SLURM_ARRAY_TASK_ID}}\" --quiet\n",
      s.name, points, job, dir, shell_word(exe), shell_word(study_file), shell_word(dir));
  out.collect_script = fmt::format(
      "#!/bin/bash\n"
      "# railnoise sweep {0}: after the array, the tables (every complete point is reused; a point whose\n"
      "# task failed runs again here).\n"
      "#SBATCH --job-name={1}-collect\n"
      "#SBATCH --ntasks=1\n"
      "#SBATCH --cpus-per-task=1\n"
      "#SBATCH --output={2}/slurm-collect-%j.out\n"
      "set -euo pipefail\n"
      "exec {3} sweep {4} --out {5} --jobs 1\n",
      s.name, job, dir, shell_word(exe), shell_word(study_file), shell_word(dir));
  out.submit = fmt::format("cd {0} && jid=$(sbatch --parsable sweep.slurm) && sbatch --dependency=afterany:$jid "
                           "sweep_collect.slurm", shell_word(dir));
  return out;
}

std::vector<std::string> write_slurm_scripts(const SlurmScripts& scripts, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir + "/points", ec);  // the sweep's folder, as a sweep makes it
  if (ec) throw IoError(fmt::format("{}: cannot create ({})", dir, ec.message()));
  output::write_file_atomic(dir + "/sweep.slurm", scripts.array_script);
  output::write_file_atomic(dir + "/sweep_collect.slurm", scripts.collect_script);
  return {"sweep.slurm", "sweep_collect.slurm"};
}

}  // namespace railnoise::sweep
