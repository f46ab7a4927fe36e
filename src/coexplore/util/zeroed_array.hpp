#pragma once
// A fixed-size array whose elements start as zero bytes, allocated by calloc. For a large
// allocation calloc takes fresh pages from the kernel, which are zero already, so nothing is
// written: a page is mapped when a cell in it is first touched. A per-cell array of a
// 1000 x 1000 map (8 MB of doubles) then costs only the pages of the part explored so far,
// where a std::vector writes every element (each 4 KiB page a fault, about 1-3 us here).
//
// T is trivially copyable and its value-initialised state is all zero bytes (arithmetic
// types, and enums whose 0 is the default). The size is fixed at construction; assign a new
// array to change it.
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <type_traits>

namespace coex {

template <class T>
class ZeroedArray {
    static_assert(std::is_trivially_copyable_v<T>, "ZeroedArray holds trivially copyable values");

public:
    ZeroedArray() = default;
    explicit ZeroedArray(std::size_t n) : data_(allocate(n, true)), size_(n) {}
    ZeroedArray(const ZeroedArray& o) : data_(allocate(o.size_, false)), size_(o.size_) {
        if (size_) std::memcpy(data_.get(), o.data_.get(), size_ * sizeof(T));
    }
    ZeroedArray(ZeroedArray&& o) noexcept : data_(std::move(o.data_)), size_(o.size_) { o.size_ = 0; }
    ZeroedArray& operator=(const ZeroedArray& o) {
        if (this != &o) *this = ZeroedArray(o);
        return *this;
    }
    ZeroedArray& operator=(ZeroedArray&& o) noexcept {
        data_ = std::move(o.data_);
        size_ = o.size_;
        o.size_ = 0;
        return *this;
    }

    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    /// n entries: a fresh array of zeros when the size is not n (the values are gone then), else
    /// the same array. Whether it made a fresh one.
    bool ensure_size(std::size_t n) {
        if (size_ == n) return false;
        *this = ZeroedArray(n);
        return true;
    }
    T* data() { return data_.get(); }
    const T* data() const { return data_.get(); }
    T* begin() { return data_.get(); }
    T* end() { return data_.get() + size_; }
    const T* begin() const { return data_.get(); }
    const T* end() const { return data_.get() + size_; }
    T& operator[](std::size_t i) { return data_[i]; }
    const T& operator[](std::size_t i) const { return data_[i]; }

private:
    struct Free {
        void operator()(T* p) const { std::free(p); }
    };
    static T* allocate(std::size_t n, bool zero) {
        if (n == 0) return nullptr;
        void* p = zero ? std::calloc(n, sizeof(T)) : std::malloc(n * sizeof(T));
        if (!p) throw std::bad_alloc();
        return static_cast<T*>(p);
    }
    std::unique_ptr<T[], Free> data_;
    std::size_t size_ = 0;
};

}  // namespace coex
