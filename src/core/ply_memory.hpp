#pragma once

#include <cstddef>
#include <vector>

namespace igstudio {

// Asks the kernel for transparent huge pages on [data, data + bytes). First touch of fresh
// 4 KB pages runs at about 400 MB/s on our machines, with huge pages about 15x faster, and a
// big mesh touches hundreds of MB. Small ranges are left alone.
void adviseHugePages(void* data, std::size_t bytes);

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
