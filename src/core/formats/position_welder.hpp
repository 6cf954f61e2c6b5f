#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

namespace igstudio {

// Gives one index per distinct position (exact float equality; -0 and +0 are one position),
// appending new positions to `positions`. For formats that repeat every corner (STL). An
// open-addressing table of indices into `positions`: std::unordered_map, one node per
// position, made a binary STL load 20x slower than the PLY path.
class PositionWelder {
  public:
    // `expectedCorners`: how many positions index() will see, to size the table once.
    PositionWelder(std::vector<glm::vec3>& positions, std::size_t expectedCorners);
    std::uint32_t index(const glm::vec3& position);

  private:
    void grow();
    [[nodiscard]] std::size_t slotOf(const glm::vec3& position) const;

    static constexpr std::uint32_t kEmpty = 0xFFFFFFFFU;
    std::vector<glm::vec3>& positions_;
    std::vector<std::uint32_t> table_;
    std::size_t mask_ = 0;
};

}  // namespace igstudio
