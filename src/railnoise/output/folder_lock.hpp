// SPDX-License-Identifier: GPL-3.0-or-later
// One railnoise process at a time writes a results folder: two runs into one folder would mix
// their files or replace each other's mid-write.
#pragma once

#include <string>

namespace railnoise::output {

// Holds ".<name>.lock" beside the results folder with an exclusive flock(2) while alive; the lock
// goes with the process, so a killed run never leaves a folder locked. Another process that asks
// for the same folder gets an IoError naming the process that holds it. Within one process the
// lock is shared (the command line holds it for the whole run, the staged write takes it again).
class FolderLock {
 public:
  explicit FolderLock(const std::string& folder);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  std::string path_;  // the lock file
};

}  // namespace railnoise::output
