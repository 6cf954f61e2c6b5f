#pragma once

#include <atomic>
#include <cstddef>
#include <vector>

namespace igstudio {

// Asks the kernel for transparent huge pages on [data, data + bytes). First touch of fresh
// 4 KB pages runs at about 400 MB/s on our machines, with huge pages about 15x faster, and a
// big mesh touches hundreds of MB. Small ranges are left alone.
void adviseHugePages(void* data, std::size_t bytes);

// Reserves room for `count` elements backed by huge pages, touching none of it yet, so that
// the thread that will fill the array is the one that pays for its first touch.
template <class T>
void reserveWithHugePages(std::vector<T>& values, std::size_t count) {
    values.clear();
    values.reserve(count);
    adviseHugePages(values.data(), count * sizeof(T));
}

// Resizes an empty or reusable vector to `count` elements, backing big ones with huge pages
// before the elements are first written.
template <class T>
void resizeWithHugePages(std::vector<T>& values, std::size_t count, const T& fill = T()) {
    values.clear();
    values.reserve(count);
    adviseHugePages(values.data(), count * sizeof(T));
    values.resize(count, fill);
}

// Faults in the fresh pages of [begin, end) from the end backwards, for an array that another
// thread fills from the front, its progress in `filledBytes`: the kernel's zeroing of fresh
// memory is a large part of a big load, and this way a thread that has finished its own part
// takes some of it. Stops a huge page short of the filler, or when the kernel cannot do it.
void prefaultFromTheEnd(const void* begin, const void* end,
                        const std::atomic<std::size_t>& filledBytes);

// Gives back the pages of a read-only file mapping once a reader is past them. They stay in
// the page cache (a second read still finds them there) but stop counting in the process's
// memory, so a big load does not hold the whole file and the arrays parsed from it at once.
// Disabled, it does nothing: bytes that are not such a mapping must not be discarded.
class ConsumedPages {
  public:
    ConsumedPages(const char* begin, bool enabled) : released_(begin), enabled_(enabled) {}

    // Cheap enough to call per value read: it only acts every kStep bytes.
    void consumedUpTo(const char* position) {
        if (enabled_ && position - released_ >= kStep) {
            release(position);
        }
    }

  private:
    static constexpr std::ptrdiff_t kStep = std::ptrdiff_t{4} << 20;
    void release(const char* position);

    const char* released_;
    bool enabled_;
};

}  // namespace igstudio
