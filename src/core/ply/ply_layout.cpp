#include "core/ply/ply_layout.hpp"

#include <array>
#include <limits>
#include <string_view>
#include <utility>

#include "core/load_error.hpp"

namespace igstudio {
namespace {

VertexRole roleFromName(std::string_view name) {
    static constexpr std::array<std::pair<std::string_view, VertexRole>, 18> kRoles{{
        {"x", VertexRole::X},
        {"y", VertexRole::Y},
        {"z", VertexRole::Z},
        {"nx", VertexRole::NormalX},
        {"ny", VertexRole::NormalY},
        {"nz", VertexRole::NormalZ},
        {"red", VertexRole::Red},
        {"green", VertexRole::Green},
        {"blue", VertexRole::Blue},
        {"alpha", VertexRole::Alpha},
        {"u", VertexRole::U},
        {"v", VertexRole::V},
        {"s", VertexRole::U},
        {"t", VertexRole::V},
        {"texture_u", VertexRole::U},
        {"texture_v", VertexRole::V},
        {"texture_s", VertexRole::U},
        {"texture_t", VertexRole::V},
    }};
    for (const auto& [text, role] : kRoles) {
        if (text == name) {
            return role;
        }
    }
    return VertexRole::Skip;
}

float colorDivisor(PlyScalarType type) {
    switch (type) {
        case PlyScalarType::Int8:
            return 127.0F;
        case PlyScalarType::UInt8:
            return 255.0F;
        case PlyScalarType::Int16:
            return 32767.0F;
        case PlyScalarType::UInt16:
            return 65535.0F;
        case PlyScalarType::Int32:
            return 2147483647.0F;
        case PlyScalarType::UInt32:
            return 4294967295.0F;
        case PlyScalarType::Float32:
        case PlyScalarType::Float64:
            return 1.0F;
    }
    return 1.0F;
}

[[noreturn]] void failAt(const std::string& source, std::size_t line, const std::string& what) {
    throw LoadError(source + ": line " + std::to_string(line) + ": " + what);
}

std::size_t findRole(const std::vector<VertexRole>& roles, VertexRole role) {
    for (std::size_t i = 0; i < roles.size(); ++i) {
        if (roles[i] == role) {
            return i;
        }
    }
    return kNoIndex;
}

// Keeps an attribute only when all its required components are present; a lone "nx" is
// just an unknown property. Also keeps only the first property of each role.
bool keepGroup(std::vector<VertexRole>& roles, std::initializer_list<VertexRole> required,
               std::initializer_list<VertexRole> optional) {
    bool complete = true;
    for (VertexRole role : required) {
        complete = complete && findRole(roles, role) != kNoIndex;
    }
    std::vector<VertexRole> group(required);
    group.insert(group.end(), optional);
    for (VertexRole role : group) {
        bool seen = false;
        for (VertexRole& r : roles) {
            if (r == role) {
                if (!complete || seen) {
                    r = VertexRole::Skip;
                }
                seen = true;
            }
        }
    }
    return complete;
}

void planVertices(const PlyHeader& header, const std::string& source, PlyMeshLayout& layout) {
    const PlyElement& vertex = header.elements[layout.vertexElement];
    if (vertex.count > std::numeric_limits<std::uint32_t>::max()) {
        failAt(source, vertex.headerLine,
               "element vertex declares " + std::to_string(vertex.count) +
                   " vertices, more than 32-bit indices can address");
    }
    layout.vertexCount = static_cast<std::uint32_t>(vertex.count);
    for (const PlyProperty& property : vertex.properties) {
        VertexRole role = roleFromName(property.name);
        if (property.isList) {
            if (role == VertexRole::X || role == VertexRole::Y || role == VertexRole::Z) {
                failAt(source, vertex.headerLine,
                       "vertex property '" + property.name + "' is a list, not a number");
            }
            role = VertexRole::Skip;
        }
        layout.vertexRoles.push_back(role);
    }
    for (VertexRole role : {VertexRole::X, VertexRole::Y, VertexRole::Z}) {
        if (findRole(layout.vertexRoles, role) == kNoIndex) {
            failAt(source, vertex.headerLine,
                   "element vertex has no property '" + vertexRoleName(role) + "'");
        }
    }
    keepGroup(layout.vertexRoles, {VertexRole::X, VertexRole::Y, VertexRole::Z}, {});
    layout.hasNormals = keepGroup(
        layout.vertexRoles, {VertexRole::NormalX, VertexRole::NormalY, VertexRole::NormalZ}, {});
    layout.hasColors =
        keepGroup(layout.vertexRoles, {VertexRole::Red, VertexRole::Green, VertexRole::Blue},
                  {VertexRole::Alpha});
    layout.hasTexcoords = keepGroup(layout.vertexRoles, {VertexRole::U, VertexRole::V}, {});
    for (std::size_t i = 0; i < vertex.properties.size(); ++i) {
        const VertexRole role = layout.vertexRoles[i];
        const bool isColor = role == VertexRole::Red || role == VertexRole::Green ||
                             role == VertexRole::Blue || role == VertexRole::Alpha;
        layout.vertexDivisors.push_back(isColor ? colorDivisor(vertex.properties[i].type) : 1.0F);
    }
}

void planFaces(const PlyHeader& header, const std::string& source, PlyMeshLayout& layout) {
    const PlyElement& face = header.elements[layout.faceElement];
    for (std::size_t i = 0; i < face.properties.size(); ++i) {
        const PlyProperty& property = face.properties[i];
        if (property.name != "vertex_indices" && property.name != "vertex_index") {
            continue;
        }
        if (!property.isList) {
            failAt(source, face.headerLine,
                   face.name + " property '" + property.name + "' must be a list");
        }
        if (!isIntegerType(property.type)) {
            failAt(source, face.headerLine,
                   face.name + " property '" + property.name + "' has non-integer items (" +
                       scalarTypeName(property.type) + ")");
        }
        if (layout.faceIndexProperty != kNoIndex) {
            failAt(source, face.headerLine,
                   face.name + " element has both vertex_indices and vertex_index");
        }
        layout.faceIndexProperty = i;
    }
    if (layout.faceIndexProperty == kNoIndex) {
        if (face.count > 0) {
            failAt(source, face.headerLine,
                   "element " + face.name +
                       " has no list property 'vertex_indices' or 'vertex_index'");
        }
        layout.faceElement = kNoIndex;
        return;
    }
    const PlyScalarType items = face.properties[layout.faceIndexProperty].type;
    layout.stripRestart = items == PlyScalarType::UInt8    ? 0xFF
                          : items == PlyScalarType::UInt16 ? 0xFFFF
                          : items == PlyScalarType::UInt32 ? 0xFFFFFFFF
                                                           : -1;
}

}  // namespace

std::string vertexRoleName(VertexRole role) {
    switch (role) {
        case VertexRole::Skip:
            return "skipped";
        case VertexRole::X:
            return "x";
        case VertexRole::Y:
            return "y";
        case VertexRole::Z:
            return "z";
        case VertexRole::NormalX:
            return "nx";
        case VertexRole::NormalY:
            return "ny";
        case VertexRole::NormalZ:
            return "nz";
        case VertexRole::Red:
            return "red";
        case VertexRole::Green:
            return "green";
        case VertexRole::Blue:
            return "blue";
        case VertexRole::Alpha:
            return "alpha";
        case VertexRole::U:
            return "u";
        case VertexRole::V:
            return "v";
    }
    return "unknown";
}

PlyMeshLayout planMeshLayout(const PlyHeader& header, const std::string& sourceName,
                             bool verticesOnly) {
    PlyMeshLayout layout;
    layout.vertexElement = header.findElement("vertex");
    if (layout.vertexElement == kNoIndex) {
        // A misspelt 'element' before the first element was skipped as free text: say so.
        std::string skipped;
        for (const PlyHeaderLine& line : header.skippedLines) {
            skipped += (skipped.empty() ? " (skipped as no PLY keyword: line " : ", line ") +
                       std::to_string(line.number) + " '" + line.text + "'";
        }
        throw LoadError(sourceName + ": line " + std::to_string(header.headerLines) +
                        ": the header declares no 'vertex' element" +
                        (skipped.empty() ? skipped : skipped + ")"));
    }
    planVertices(header, sourceName, layout);
    if (verticesOnly) {
        for (VertexRole& role : layout.vertexRoles) {
            if (role != VertexRole::X && role != VertexRole::Y && role != VertexRole::Z) {
                role = VertexRole::Skip;
            }
        }
        layout.hasNormals = layout.hasColors = layout.hasTexcoords = false;
    } else {
        layout.faceElement = header.findElement("face");
        // Scans of the 1990s (Stanford, Georgia Tech) store their faces as strips instead.
        if (layout.faceElement == kNoIndex) {
            layout.faceElement = header.findElement("tristrips");
            layout.faceStrips = layout.faceElement != kNoIndex;
        }
        if (layout.faceElement != kNoIndex) {
            planFaces(header, sourceName, layout);
        }
    }
    return layout;
}

}  // namespace igstudio
