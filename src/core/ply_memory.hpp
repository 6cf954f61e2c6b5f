#pragma once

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

}  // namespace igstudio
