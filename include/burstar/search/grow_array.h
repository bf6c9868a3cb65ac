#pragma once

#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <new>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "burstar/search/mapped_memory.h"

namespace burstar
{
    /// The part of std::vector the search's per-state arrays use, for trivially copyable elements, grown without
    /// copying. A std::vector copies all its elements when it outgrows its capacity: for the lattice's hundreds of
    /// megabytes that is a pause of up to hundreds of milliseconds in one expansion, during which the search
    /// cannot look at its termination condition. Small arrays live on the heap (realloc); from
    /// mapped_memory::kOwnPagesBytes on, an array has pages of its own that mremap moves in microseconds (glibc's
    /// realloc does that only above a threshold it raises at run time, to 32 MB). Elements are appended and
    /// removed at the end only.
    template <typename T>
    class GrowArray
    {
        static_assert(std::is_trivially_copyable_v<T>, "GrowArray moves its elements with realloc");

    public:
        GrowArray() = default;
        ~GrowArray() { release(); }
        GrowArray(const GrowArray &) = delete;
        GrowArray &operator=(const GrowArray &) = delete;
        GrowArray(GrowArray &&other) noexcept { swap(other); }
        GrowArray &operator=(GrowArray &&other) noexcept
        {
            swap(other);
            return *this;
        }

        std::size_t size() const { return size_; }
        bool empty() const { return size_ == 0; }
        T *data() { return data_; }
        const T *data() const { return data_; }
        T *begin() { return data_; }
        T *end() { return data_ + size_; }
        const T *begin() const { return data_; }
        const T *end() const { return data_ + size_; }
        T &operator[](std::size_t i) { return data_[i]; }
        const T &operator[](std::size_t i) const { return data_[i]; }
        T &front() { return data_[0]; }
        const T &front() const { return data_[0]; }
        T &back() { return data_[size_ - 1]; }
        const T &back() const { return data_[size_ - 1]; }

        /// Keeps the memory for the next use.
        void clear() { size_ = 0; }

        void push_back(const T &value)
        {
            if (size_ == capacity_)
            {
                const T copy = value;  // value may live in this array
                reserveFor(size_ + 1);
                data_[size_++] = copy;
                return;
            }
            data_[size_++] = value;
        }

        void pop_back() { --size_; }

        void resize(std::size_t count) { resize(count, T()); }

        void resize(std::size_t count, const T &value)
        {
            if (count > size_)
            {
                reserveFor(count);
                for (std::size_t i = size_; i < count; ++i)
                    data_[i] = value;
            }
            size_ = count;
        }

        void assign(std::size_t count, const T &value)
        {
            size_ = 0;
            resize(count, value);
        }

        /// Appends; position must be end().
        void insert(const T *position, const T *first, const T *last)
        {
            requireEnd(position);
            const auto count = static_cast<std::size_t>(last - first);
            reserveFor(size_ + count);
            std::memcpy(static_cast<void *>(data_ + size_), first, count * sizeof(T));
            size_ += count;
        }

        /// Appends count copies of value; position must be end().
        void insert(const T *position, std::size_t count, const T &value)
        {
            requireEnd(position);
            resize(size_ + count, value);
        }

        void swap(GrowArray &other) noexcept
        {
            std::swap(data_, other.data_);
            std::swap(size_, other.size_);
            std::swap(capacity_, other.capacity_);
        }

    private:
        static bool mapped(std::size_t capacity) { return mapped_memory::ownPages(capacity * sizeof(T)); }

        void reserveFor(std::size_t count)
        {
            if (count <= capacity_)
                return;
            std::size_t capacity = capacity_ < 16 ? 16 : 2 * capacity_;
            if (capacity < count)
                capacity = count;
            const std::size_t bytes = capacity * sizeof(T);
            void *grown = nullptr;
            if (!mapped(capacity))
                grown = std::realloc(static_cast<void *>(data_), bytes);
            else if (mapped(capacity_))
            {
                grown = mapped_memory::remap(static_cast<void *>(data_), capacity_ * sizeof(T), bytes);
            }
            else
            {
                // From the heap to pages of its own: one copy, of less than kOwnPagesBytes.
                grown = mapped_memory::map(bytes);
                if (grown)
                {
                    if (size_ != 0)
                        std::memcpy(grown, static_cast<const void *>(data_), size_ * sizeof(T));
                    std::free(data_);
                }
            }
            if (!grown)
                throw std::bad_alloc();
            data_ = static_cast<T *>(grown);
            capacity_ = capacity;
        }

        void release()
        {
            if (mapped(capacity_))
                mapped_memory::unmap(static_cast<void *>(data_), capacity_ * sizeof(T));
            else
                std::free(data_);
            data_ = nullptr;
            size_ = 0;
            capacity_ = 0;
        }

        void requireEnd(const T *position) const
        {
            if (position != data_ + size_)
                throw std::logic_error("GrowArray inserts at the end only");
        }

        T *data_{nullptr};
        std::size_t size_{0};
        std::size_t capacity_{0};
    };
}  // namespace burstar
