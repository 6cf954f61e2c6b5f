#include "core/position_welder.hpp"

#include <bit>

namespace igstudio {

std::size_t PositionWelder::KeyHash::operator()(const Key& key) const {
    // Keys never hold -0 (see index), so equal keys have equal bits.
    std::uint64_t hash = std::bit_cast<std::uint32_t>(key.x);
    hash = hash * 0x9E3779B97F4A7C15ULL ^ std::bit_cast<std::uint32_t>(key.y);
    hash = hash * 0x9E3779B97F4A7C15ULL ^ std::bit_cast<std::uint32_t>(key.z);
    return static_cast<std::size_t>(hash ^ (hash >> 29));
}

std::uint32_t PositionWelder::index(const glm::vec3& position) {
    // Adding 0 turns -0 into +0, so both weld to one vertex.
    const Key key{position.x + 0.0F, position.y + 0.0F, position.z + 0.0F};
    const auto [entry, inserted] =
        indices_.try_emplace(key, static_cast<std::uint32_t>(positions_.size()));
    if (inserted) {
        positions_.push_back(position);
    }
    return entry->second;
}

}  // namespace igstudio
