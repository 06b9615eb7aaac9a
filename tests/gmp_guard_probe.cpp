// gmp_guard_probe: a death test of psp::install_gmp_allocation_guard.
//
// Each case runs in a forked child with its address space limited
// (setrlimit RLIMIT_AS, as `ulimit -v` does), makes GMP allocate far more
// than the limit, and must end the way the guard promises; the parent reads
// the child's exit status and standard error. Exit 0 when every case
// behaves, 1 otherwise (with what went wrong).
//
//   default   the default handler: stderr says "out of memory", exit 3
//   handler   a registered handler is called with the size that failed
//             (it prints it and _exits 7)
//   returns   a handler that returns: the default still ends the process
//   realloc   growing an existing number (GMP's reallocate) fails: exit 3
//   fine      under the guard, GMP works normally when memory suffices
#include "exact/core/numbers.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <functional>
#include <string>

namespace {

constexpr rlim_t kLimit = rlim_t{128} << 20;  // 128 MiB of address space
// 3^(10^10) has about 1.6e10 bits = 2 GB: GMP's first allocation for it
// fails at once.
constexpr unsigned long kHugeExponent = 10000000000ul;

void limit_memory() {
  struct rlimit r;
  r.rlim_cur = r.rlim_max = kLimit;
  if (setrlimit(RLIMIT_AS, &r) != 0) {
    std::perror("setrlimit");
    _exit(90);
  }
}

void huge_power() {
  mpz_t x;
  mpz_init(x);
  mpz_ui_pow_ui(x, 3, kHugeExponent);
  std::printf("computed %zu bits: the limit did not bite\n", mpz_sizeinbase(x, 2));
  _exit(91);
}

void say_bytes(std::size_t bytes) {
  std::fprintf(stderr, "handler called for %zu bytes\n", bytes);
  std::fflush(stderr);
  _exit(7);
}

void returns(std::size_t) { std::fputs("handler returned\n", stderr); }

struct Outcome {
  int status = -1;  // exit status, or 128 + signal
  std::string err;
};

Outcome run(const std::function<void()>& child) {
  int pipefd[2];
  if (pipe(pipefd) != 0) return {};
  const pid_t pid = fork();
  if (pid == 0) {
    close(pipefd[0]);
    dup2(pipefd[1], 2);
    child();
    _exit(92);
  }
  close(pipefd[1]);
  Outcome o;
  char buf[512];
  for (ssize_t n; (n = read(pipefd[0], buf, sizeof buf)) > 0;) o.err.append(buf, static_cast<size_t>(n));
  close(pipefd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  o.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return o;
}

int failures = 0;

void expect(const char* name, const Outcome& o, int status, const char* says,
            const char* and_says = "") {
  const bool ok = o.status == status && o.err.find(says) != std::string::npos &&
                  o.err.find(and_says) != std::string::npos;
  std::printf("%-8s %s: exit %d, stderr \"%s\"\n", name, ok ? "ok" : "FAILED", o.status,
              o.err.substr(0, o.err.find('\n')).c_str());
  if (!ok) {
    std::printf("         expected exit %d and stderr containing \"%s\" \"%s\"\n", status, says,
                and_says);
    ++failures;
  }
}

}  // namespace

int main() {
  expect("default", run([] {
           psp::install_gmp_allocation_guard();
           limit_memory();
           huge_power();
         }),
         psp::kOutOfMemoryExit, "psp: out of memory (GMP needed ");
  expect("handler", run([] {
           psp::install_gmp_allocation_guard(say_bytes);
           limit_memory();
           huge_power();
         }),
         7, "handler called for ");
  expect("returns", run([] {
           psp::install_gmp_allocation_guard(returns);
           limit_memory();
           huge_power();
         }),
         psp::kOutOfMemoryExit, "handler returned", "psp: out of memory");
  expect("realloc", run([] {
           psp::install_gmp_allocation_guard();
           mpz_t x;
           mpz_init_set_ui(x, 1);  // a small number first, then grow it in place
           limit_memory();
           mpz_mul_2exp(x, x, 8ul * 1024 * 1024 * 1024);  // 1 GiB of limbs: realloc
           _exit(91);
         }),
         psp::kOutOfMemoryExit, "out of memory");
  expect("fine", run([] {
           psp::install_gmp_allocation_guard();
           limit_memory();
           psp::Int x;
           mpz_ui_pow_ui(x.get_mpz_t(), 3, 100000);
           const psp::Rat q(x, x + 1);
           std::fprintf(stderr, "digits %zu\n", x.get_str().size());
           _exit(q < 1 && x.get_str().size() == 47713 ? 0 : 1);
         }),
         0, "digits 47713");
  if (failures) std::printf("%d case(s) failed\n", failures);
  return failures ? 1 : 0;
}
