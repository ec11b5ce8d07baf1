#pragma once
// The process's resident memory, for limits that bound the whole process.

#include <cstdint>

namespace mpm::cli {

/// Resident set size in bytes (Linux: /proc/self/statm); 0 if it cannot be read.
std::uint64_t residentBytes();

}  // namespace mpm::cli
