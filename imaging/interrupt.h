// SPDX-License-Identifier: Apache-2.0
// What an interrupted command must undo before it dies: the temporary files of writes in
// flight (atomic_file.h) and the process groups of running children (validation's POV-Ray).
// The registries are fixed arrays of atomics, so the signal handler touches no allocator and
// no lock (only async-signal-safe calls: unlink, kill, waitpid, nanosleep, signal, raise).
#pragma once

#include <sys/types.h>
#include <string>

namespace specula::detail {

/// Installs the handlers of the command: SIGTERM, SIGINT and SIGHUP remove every registered
/// temporary file, pass the signal on to every registered process group, give the children up
/// to half a second to end (and remove their own temporary files), SIGKILL the groups, then end
/// the process by the same signal (so the exit status still says what happened). SIGXFSZ is ignored, so a write past
/// the file-size limit fails with EFBIG and is reported like any failed write (its temporary
/// file removed) instead of killing the process with the partial file left behind.
void install_interrupt_cleanup();

/// For a command that can end early with what it has (validate, which then reports the cases
/// it finished): from now on the first SIGINT, SIGTERM or SIGHUP kills the registered process
/// groups and sets interrupted() instead of ending the process; a second one ends it as above.
void defer_interrupts();
/// Whether a deferred interrupt arrived; the signal's number, 0 if none.
int interrupted();

/// A temporary file that the handler removes if the process is interrupted; returns a slot for
/// forget_temp (-1 when all slots are taken: the file is then not cleaned up by the handler).
int remember_temp(const std::string& path);
void forget_temp(int slot);

/// A child's process group that the handler kills; returns a slot for forget_group (-1 when
/// full). Children also die with their parent by PR_SET_PDEATHSIG (process.cpp), which covers
/// SIGKILL of the parent, where no handler runs.
int remember_group(pid_t pgid);
void forget_group(int slot);

}  // namespace specula::detail
