#include "core/memory_budget.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "core/error.h"

namespace glint {

namespace {

// The address space this process already uses, from /proc/self/statm (pages).
double used_address_space() {
    FILE* statm = std::fopen("/proc/self/statm", "r");
    if (!statm) return 0.0;
    unsigned long pages = 0;
    const int read = std::fscanf(statm, "%lu", &pages);
    std::fclose(statm);
    return read == 1 ? double(pages) * double(sysconf(_SC_PAGE_SIZE)) : 0.0;
}

}  // namespace

void check_memory_for(size_t bytes, const std::string& file, const std::string& doing) {
    double left = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
    rlimit limit{};
    if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
        left = std::min(left, double(limit.rlim_cur) - used_address_space());
    if (double(bytes) <= left) return;
    constexpr double kMiB = 1024.0 * 1024.0;
    throw InputError(file, "",
                     "out of memory while " + doing + ": it needs about " +
                         std::to_string(long(double(bytes) / kMiB)) + " MiB, " +
                         std::to_string(long(std::max(left, 0.0) / kMiB)) + " MiB are left");
}

}  // namespace glint
