#include "core/formats/position_welder.hpp"

#include <algorithm>
#include <bit>

namespace igstudio {

PositionWelder::PositionWelder(std::vector<glm::vec3>& positions, std::size_t expectedCorners)
    : positions_(positions) {
    // Twice the corners at most (a closed mesh has about half as many vertices as corners/3):
    // the table stays at most half full without growing.
    const std::size_t slots = std::bit_ceil(std::max<std::size_t>(16, expectedCorners));
    table_.assign(slots, kEmpty);
    mask_ = slots - 1;
}

std::size_t PositionWelder::slotOf(const glm::vec3& position) const {
    std::uint64_t hash = std::bit_cast<std::uint32_t>(position.x);
    hash = hash * 0x9E3779B97F4A7C15ULL ^ std::bit_cast<std::uint32_t>(position.y);
    hash = hash * 0x9E3779B97F4A7C15ULL ^ std::bit_cast<std::uint32_t>(position.z);
    hash *= 0x9E3779B97F4A7C15ULL;
    return static_cast<std::size_t>(hash ^ (hash >> 32)) & mask_;
}

void PositionWelder::grow() {
    table_.assign(table_.size() * 2, kEmpty);
    mask_ = table_.size() - 1;
    for (std::size_t i = 0; i < positions_.size(); ++i) {
        std::size_t slot = slotOf(positions_[i]);
        while (table_[slot] != kEmpty) {
            slot = (slot + 1) & mask_;
        }
        table_[slot] = static_cast<std::uint32_t>(i);
    }
}

std::uint32_t PositionWelder::index(const glm::vec3& position) {
    // Adding 0 turns -0 into +0, so both weld to one vertex and equal positions have equal bits.
    const glm::vec3 key(position.x + 0.0F, position.y + 0.0F, position.z + 0.0F);
    std::size_t slot = slotOf(key);
    while (table_[slot] != kEmpty) {
        if (positions_[table_[slot]] == key) {
            return table_[slot];
        }
        slot = (slot + 1) & mask_;
    }
    const auto index = static_cast<std::uint32_t>(positions_.size());
    table_[slot] = index;
    positions_.push_back(key);
    if (positions_.size() * 2 > table_.size()) {
        grow();
    }
    return index;
}

}  // namespace igstudio
