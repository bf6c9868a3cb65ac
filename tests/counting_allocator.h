#pragma once

// Counts heap allocations made by one thread while an AllocationCounter is alive, by replacing the global
// operator new for the whole test program. Replacement functions may be defined once per program: include this
// header from one source file of a test executable only.

#include <atomic>
#include <cstdlib>
#include <new>

namespace burstar_test
{
    inline std::atomic<long> allocationCount{0};
    inline thread_local bool countAllocations = false;

    /// Counts this thread's allocations from construction until stop() or destruction.
    class AllocationCounter
    {
    public:
        AllocationCounter()
        {
            allocationCount = 0;
            countAllocations = true;
        }
        ~AllocationCounter() { countAllocations = false; }
        AllocationCounter(const AllocationCounter &) = delete;
        AllocationCounter &operator=(const AllocationCounter &) = delete;

        /// Stops counting; returns the allocations counted.
        long stop()
        {
            countAllocations = false;
            return allocationCount.load();
        }
    };
}  // namespace burstar_test

void *operator new(std::size_t size)
{
    if (burstar_test::countAllocations)
        ++burstar_test::allocationCount;
    if (void *memory = std::malloc(size ? size : 1))
        return memory;
    throw std::bad_alloc();
}
// The nothrow form too (std::stable_sort's buffer): under AddressSanitizer it would otherwise come from ASan's
// allocator and go back through the free() below, which ASan reports as a mismatch.
void *operator new(std::size_t size, const std::nothrow_t &) noexcept
{
    if (burstar_test::countAllocations)
        ++burstar_test::allocationCount;
    return std::malloc(size ? size : 1);
}
void operator delete(void *memory) noexcept { std::free(memory); }
void operator delete(void *memory, std::size_t) noexcept { std::free(memory); }
void operator delete(void *memory, const std::nothrow_t &) noexcept { std::free(memory); }
