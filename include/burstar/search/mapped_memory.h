#pragma once

#include <sys/mman.h>

#include <cstddef>

namespace burstar
{
    /// Large per-state arrays and hash tables of the search live in pages of their own (mmap), zeroed by the
    /// system when first touched. From kHugePageBytes on they ask for transparent huge pages (where the system
    /// gives them on request, as with Linux's default "madvise" setting): a lattice of millions of states is
    /// touched at random, and with 4 KB pages its first touches cost a page fault each and its lookups a TLB
    /// miss each.
    namespace mapped_memory
    {
        constexpr std::size_t kHugePageBytes = std::size_t(2) << 20;
        /// From this size on an array or table gets pages of its own; below it the heap serves it better.
        constexpr std::size_t kOwnPagesBytes = std::size_t(1) << 20;

        inline bool ownPages(std::size_t bytes) { return bytes >= kOwnPagesBytes; }

        /// Advises huge pages for [data, data + bytes) if it is large enough; harmless where they are off.
        inline void adviseHugePages(void *data, std::size_t bytes)
        {
#ifdef MADV_HUGEPAGE
            if (bytes >= kHugePageBytes)
                ::madvise(data, bytes, MADV_HUGEPAGE);
#else
            (void)data;
            (void)bytes;
#endif
        }

        /// bytes of zeroed memory in pages of their own, or null.
        inline void *map(std::size_t bytes)
        {
            void *data = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
            if (data == MAP_FAILED)
                return nullptr;
            adviseHugePages(data, bytes);
            return data;
        }

        /// data moved to bytes (contents kept, the rest zeroed), or null (data then unchanged).
        inline void *remap(void *data, std::size_t oldBytes, std::size_t bytes)
        {
            void *grown = ::mremap(data, oldBytes, bytes, MREMAP_MAYMOVE);
            if (grown == MAP_FAILED)
                return nullptr;
            adviseHugePages(grown, bytes);
            return grown;
        }

        inline void unmap(void *data, std::size_t bytes) { ::munmap(data, bytes); }
    }  // namespace mapped_memory
}  // namespace burstar
