#include "cli/exit_status.hpp"

#include "checker/checker.hpp"
#include "cli/args.hpp"
#include "cli/limits.hpp"
#include "exact/core/exit_codes.hpp"
#include "exact/core/scene.hpp"

#include <exception>
#include <iostream>
#include <new>
#include <stdexcept>

namespace psp::cli {

const char* kExitCodesHelp =
    "exit codes (docs/exit-codes.md): 0 done; 1 a negative answer (rejected, wrong,\n"
    "  not certified, a bug found); 2 a usage error or a malformed input; 3 a limit\n"
    "  (--max-nodes, --time-limit, --max-memory) stopped the command; 4 an internal\n"
    "  error or a failed write.\n";

int exit_status_of_exception(const std::string& command) {
  const std::string who = "psp " + command;
  try {
    throw;
  } catch (const UsageError& e) {
    std::cerr << e.what() << '\n';
    return kExitUsage;
  } catch (const InputError& e) {
    std::cerr << "psp: " << e.what() << '\n';
    return kExitUsage;
  } catch (const check::MalformedFile& e) {
    std::cerr << who << ": " << e.what() << '\n';
    return kExitUsage;
  } catch (const std::invalid_argument& e) {
    // The library's word for an argument it cannot take: a window, an
    // option combination, a scene the visibility trim does not fit.
    std::cerr << who << ": " << e.what() << '\n';
    return kExitUsage;
  } catch (const LimitError& e) {
    std::cerr << e.what() << '\n';
    return kExitLimit;
  } catch (const std::bad_alloc&) {
    std::cerr << who << ": out of memory\n";
    return kExitLimit;
  } catch (const std::exception& e) {
    std::cerr << who << ": error: " << e.what() << '\n';
    return kExitInternal;
  } catch (...) {
    std::cerr << who << ": error: an unknown exception\n";
    return kExitInternal;
  }
}

}  // namespace psp::cli
