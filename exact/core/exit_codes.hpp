// The exit codes of every psp command and of psp-check: one table
// (docs/exit-codes.md), so that a script or CI job can tell a negative
// answer from a failure to answer.
#pragma once

namespace psp {

// Success: built, VERIFIED, CORRECT, every claim as proven, no bug found.
inline constexpr int kExitOk = 0;
// A negative answer, reached in full: REJECTED, a wrong tree (audit), a claim
// whose verdict is not the proven one, an exact-build failure (fuzz), facts
// that could not be certified (build --certify).
inline constexpr int kExitRejected = 1;
// No answer, the caller's side: a usage error, an input that cannot be read,
// is malformed or that the command cannot take (FILE:LINE: reason).
inline constexpr int kExitUsage = 2;
// No answer: --time-limit, --max-memory, --max-nodes (or memory) ran out.
inline constexpr int kExitLimit = 3;
// No answer, our side: an internal error (a bug) or a failed write (a full
// disk, a closed stdout). Never a verdict about the input.
inline constexpr int kExitInternal = 4;

}  // namespace psp
