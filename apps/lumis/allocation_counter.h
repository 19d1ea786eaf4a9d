// Counting heap allocations, for `lumis bench`: the bench proves that the render loop does not
// allocate (target: 0 allocations per shading point), since an allocation per ray or per sample
// costs a lock or a cache miss in malloc and scales badly across threads.
//
// allocation_counter.cpp replaces the global operator new and operator delete of the program
// that links it (every replaceable form of C++17 [new.delete]: single and array, aligned and
// not, throwing and nothrow, sized and unsized delete). They forward to malloc / aligned_alloc
// and free, and while counting is on they add one to a relaxed atomic counter per successful
// operator new, from any thread. Only the lumis executable links it (the library does not), so
// no other program has its allocator replaced.
//
// What it sees: everything that allocates through operator new, i.e. all C++ containers,
// std::function, make_shared, std::string, … in lumis, oneTBB's and the standard library's C++
// code. Not seen: direct malloc calls (Embree allocates its BVH with its own aligned malloc;
// oneTBB's scalable allocator, if used, takes memory from the OS itself).
//
//   start_counting_allocations();
//   render(...);                       // warm: thread pool and per-thread scratch already made
//   const uint64_t n = stop_counting_allocations();
//
// The counter is one process-wide number, so keep other threads quiet meanwhile. Relaxed atomics
// suffice: the caller joins the counted work (e.g. the render's parallel_for returns) before
// stop, which orders every increment before the final load.
#pragma once

#include <cstdint>

namespace lumis::cli {

// Resets the count to 0 and counts every operator new from now on, in every thread.
void start_counting_allocations();
// Stops counting and returns the number of allocations since start_counting_allocations().
uint64_t stop_counting_allocations();

} // namespace lumis::cli
