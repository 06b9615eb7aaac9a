// The default of every --jobs (issue 14): the CPUs the process may use.
#include "exact/core/cpus.hpp"

#include <catch2/catch.hpp>
#include <sched.h>

TEST_CASE("cgroup v2 cpu.max: quota over period, rounded up; no quota is 0", "[cpus]") {
  CHECK(psp::cpus_of_cpu_max("max 100000") == 0);
  CHECK(psp::cpus_of_cpu_max("100000 100000") == 1);
  CHECK(psp::cpus_of_cpu_max("150000 100000\n") == 2);
  CHECK(psp::cpus_of_cpu_max("50000 100000") == 1);
  CHECK(psp::cpus_of_cpu_max("400000 100000") == 4);
  CHECK(psp::cpus_of_cpu_max("") == 0);
  CHECK(psp::cpus_of_cpu_max("garbage") == 0);
  CHECK(psp::cpus_of_cpu_max("100000 0") == 0);
  CHECK(psp::cpus_of_cpu_max("-5 100000") == 0);
}

TEST_CASE("available_cpus follows the affinity mask", "[cpus]") {
  cpu_set_t saved;
  REQUIRE(sched_getaffinity(0, sizeof saved, &saved) == 0);
  const int all = psp::available_cpus();
  CHECK(all >= 1);
  CHECK(all <= CPU_COUNT(&saved));
  int first = -1;
  for (int c = 0; c < CPU_SETSIZE && first < 0; ++c)
    if (CPU_ISSET(c, &saved)) first = c;
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(first, &one);
  REQUIRE(sched_setaffinity(0, sizeof one, &one) == 0);
  CHECK(psp::available_cpus() == 1);
  REQUIRE(sched_setaffinity(0, sizeof saved, &saved) == 0);
  CHECK(psp::available_cpus() == all);
}
