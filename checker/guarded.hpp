// One way for every check to turn what its body throws into a verdict
// (docs/exit-codes.md): a Reject is REJECTED (malformed: exit 2), the time
// limit or memory is STOPPED (exit 3), a spent work budget is REJECTED (the
// certificate asks for more work than its size allows), anything else is
// the checker's own failure, ERROR (exit 4) -- never a verdict on the files.
#pragma once

#include "checker/checker.hpp"
#include "checker/linalg.hpp"
#include "checker/lines.hpp"

#include <new>
#include <stdexcept>
#include <string>

namespace psp::check {

// Thrown by a check that passed its deadline.
struct TimeLimit {};

// Runs body(), which sets v.verified (and the message) when it verifies.
template <class Body>
void guarded(Verdict& v, double time_limit, const std::string& certificate_name, Body&& body) {
  try {
    body();
  } catch (const Reject& r) {
    v.verified = false;
    v.malformed = r.malformed;
    v.message = "REJECTED: " + r.what;
  } catch (const TimeLimit&) {
    v.verified = false;
    v.limit_exceeded = true;
    v.message = "STOPPED: the time limit of " + std::to_string(time_limit) + " s was reached; nothing verified";
  } catch (const WorkBudget::Spent&) {
    v.verified = false;
    v.message = "REJECTED: " + certificate_name +
                ": the certificate asks for more work than its size allows (docs/trust-base.md)";
  } catch (const std::bad_alloc&) {
    v.verified = false;
    v.limit_exceeded = true;
    v.message = "STOPPED: out of memory while checking; nothing verified";
  } catch (const std::exception& e) {
    // Every rule rejects with a Reject; anything else is the checker's own failure.
    v.verified = false;
    v.internal_error = true;
    v.message = std::string("ERROR: an internal error of the checker: ") + e.what() + "; nothing verified";
  }
}

}  // namespace psp::check
