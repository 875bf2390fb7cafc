// A node that dies on a fault (an abort, as a failed roscpp assertion ends in, a segmentation
// fault, ...) prints its stack to standard error first, so that a crash seen once in a long study
// leaves the place it happened in the node's log (the supervised evolver keeps going after it).
#pragma once

namespace lamarck_conversions {

/// Installs the handler for SIGABRT, SIGSEGV, SIGBUS, SIGFPE and SIGILL: it writes
/// "<program>: fatal signal N (name); its stack:" and the frames (library, symbol, offset) to
/// standard error, then dies of the same signal as it would have without it. Call it once, at
/// the start of main; `program` must outlive the process (a string literal).
void installCrashReport(const char* program);

}  // namespace lamarck_conversions
