// IsolatedRead: a mesh read in a forked child process (ReadMeshOptions::isolate). The child runs
// the read, writes the result (or its error) to a pipe and ends with _exit; the parent waits with
// a time limit. A crash, an abort or a hang of a third-party importer on a malformed file thus
// becomes an error message, and nothing of the reading process is touched.
//
// For tests, STRINGSCULPT_TEST_READER_FAULT=crash|abort|hang|silent|oom makes the child fault in
// that way before reading (nothing else reads it; oom: it maps memory until its limit refuses).
#pragma once

#include "interchange/MeshReader.h"

#include <functional>

namespace interchange::detail {

using MeshReadFunction = std::function<std::optional<MeshReadResult>(QString* error)>;

/// Runs `read` in a child process; its result, or nullopt with *error: the child's own error, or
/// what became of the child ("crashed (SIGSEGV)", "stopped after N s"). `what` names the file in
/// those messages ("path").
/// keepGoing (may be empty) is asked about ten times a second; false stops the child and gives
/// "reading was cancelled".
/// memoryBudgetBytes (> 0): the child's data limit (RLIMIT_DATA) is what it has mapped at the
/// fork plus this; an allocation beyond it fails, and the read ends with "ran out of memory".
std::optional<MeshReadResult> readInChildProcess(const MeshReadFunction& read, const QString& what,
                                                 double timeLimitSeconds,
                                                 const std::function<bool()>& keepGoing,
                                                 QString* error,
                                                 std::uint64_t memoryBudgetBytes = 0);

/// The default memory budget of a child that reads a file of `fileBytes` (see
/// ReadMeshOptions::memoryLimitBytes).
std::uint64_t defaultReaderMemoryBudget(std::uint64_t fileBytes);

} // namespace interchange::detail
