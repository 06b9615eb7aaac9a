// How many CPUs this process may use: the default of every --jobs option.
//
// Not std::thread::hardware_concurrency() (the machine's CPUs): under
// `taskset`, a batch scheduler's CPU set (Slurm, cgroup cpusets) or a
// container's CPU quota the process may use fewer, and more threads than
// CPUs only share them.
#pragma once

namespace psp {

// The CPUs of the process's affinity mask (sched_getaffinity), lowered to the
// cgroup v2 quota `cpu.max` of its cgroup and every parent (quota / period,
// rounded up) when one is set. At least 1.
int available_cpus();

// The cgroup v2 quota alone: ceil(quota / period) of a `cpu.max` text
// ("max 100000" or "150000 100000"); 0 when there is no quota. For tests.
int cpus_of_cpu_max(const char* text);

}  // namespace psp
