#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <unordered_map>
#include <vector>

namespace igstudio {

// Gives one index per distinct position (exact float equality; -0 and +0 are one position),
// appending new positions to `positions`. For formats that repeat every corner (STL).
class PositionWelder {
  public:
    explicit PositionWelder(std::vector<glm::vec3>& positions) : positions_(positions) {}
    std::uint32_t index(const glm::vec3& position);

  private:
    struct Key {
        float x, y, z;
        bool operator==(const Key& other) const = default;
    };
    struct KeyHash {
        std::size_t operator()(const Key& key) const;
    };
    std::vector<glm::vec3>& positions_;
    std::unordered_map<Key, std::uint32_t, KeyHash> indices_;
};

}  // namespace igstudio
