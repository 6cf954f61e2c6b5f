#include "scene/graph_export.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "core/markup_escape.hpp"

namespace igstudio {
namespace {

constexpr const char* kDofColour = "#b0161b";
constexpr const char* kDofColourOnDark = "#ff9a9a";

// Up to three decimals, without trailing zeros or a negative zero: labels stay short.
std::string formatNumber(double value) {
    double rounded = std::round(value * 1000.0) / 1000.0;
    if (rounded == 0.0) {
        rounded = 0.0;
    }
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.3f", rounded);
    std::string text(buffer);
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.') {
        text.pop_back();
    }
    return text;
}

std::string formatVector(const glm::vec3& v) {
    std::string text("(");
    text += formatNumber(v.x);
    text += ", ";
    text += formatNumber(v.y);
    text += ", ";
    text += formatNumber(v.z);
    text += ')';
    return text;
}

std::string dofTag(std::size_t index) {
    return "DOF " + std::to_string(index + 1);
}

std::string dofUnit(const Dof& dof) {
    return dof.kind() == DofKind::rotation ? "°" : "";
}

std::string describeTransform(const Transform& transform, std::span<const Dof> dofs,
                              const char* dofColour) {
    std::string text;
    const std::string driver = transform.dof ? " + " + dofTag(*transform.dof) : "";
    const std::string scaled =
        transform.dof ? " + " + formatVector(transform.perUnit) + " · " + dofTag(*transform.dof)
                      : "";
    switch (transform.kind) {
        case TransformKind::translate:
            text = "translate " + formatVector(transform.vector) + scaled;
            break;
        case TransformKind::rotate:
            text = "rotate " + formatNumber(transform.angleDegrees) + "°" + driver + " about " +
                   formatVector(transform.vector);
            break;
        case TransformKind::scale:
            text = "scale " + formatVector(transform.vector) + scaled;
            break;
    }
    text = escapeMarkup(text);
    if (transform.dof) {
        std::string kind = "unknown DOF";
        if (*transform.dof < dofs.size()) {
            const Dof& dof = dofs[*transform.dof];
            kind = std::string(toString(dof.kind())) + " " + dof.name();
        }
        text = "<font color=\"" + std::string(dofColour) + "\"><b>" + text + "</b>  [" +
               dofTag(*transform.dof) + " " + escapeMarkup(kind) + "]</font>";
    }
    return text;
}

std::string hexColour(const glm::vec3& colour) {
    char buffer[16];
    const auto channel = [](float c) {
        return static_cast<int>(std::lround(std::clamp(c, 0.0F, 1.0F) * 255.0F));
    };
    std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", channel(colour.x), channel(colour.y),
                  channel(colour.z));
    return buffer;
}

bool isDark(const glm::vec3& colour) {
    return 0.2126F * colour.x + 0.7152F * colour.y + 0.0722F * colour.z < 0.4F;
}

void writeNode(std::ostream& out, const SceneNode& node, std::size_t id,
               std::span<const Dof> dofs) {
    const bool dark = node.geometry && isDark(node.geometry->colour);
    out << "  n" << id << " [label=<<b>" << escapeMarkup(node.name) << "</b>";
    for (const Transform& transform : node.transforms) {
        out << "<br align=\"left\"/>"
            << describeTransform(transform, dofs, dark ? kDofColourOnDark : kDofColour);
    }
    if (node.geometry) {
        out << "<br align=\"left\"/><i>mesh: " << escapeMarkup(node.geometry->meshName) << "</i>";
    }
    out << "<br align=\"left\"/>>";
    if (node.geometry) {
        out << ", fillcolor=\"" << hexColour(node.geometry->colour) << "\"";
        if (dark) {
            out << ", fontcolor=\"white\"";
        }
    }
    out << "];\n";
}

void writeDof(std::ostream& out, const Dof& dof, std::size_t index) {
    const std::string unit = dofUnit(dof);
    std::ostringstream range;
    range << "[" << formatNumber(dof.min()) << ", " << formatNumber(dof.max())
          << (dof.wraps() ? ")" : "]") << unit << (dof.wraps() ? ", wraps" : ", ping-pong");
    out << "  dof" << index << " [shape=ellipse, style=filled, fillcolor=\"#fde8e8\", color=\""
        << kDofColour << "\", fontcolor=\"" << kDofColour << "\", label=<<b>" << dofTag(index)
        << " " << toString(dof.kind()) << "</b><br/>" << escapeMarkup(dof.name()) << " = "
        << formatNumber(dof.value()) << unit << "<br/>" << escapeMarkup(range.str()) << "<br/>step "
        << formatNumber(dof.step()) << unit << ", speed " << formatNumber(dof.speed()) << unit
        << "/s>];\n";
}

}  // namespace

std::string graphToDot(const SceneNode& root, std::span<const Dof> dofs, std::string_view graphName,
                       std::string_view title) {
    const std::vector<const SceneNode*> nodes = distinctNodes(root);
    std::map<const SceneNode*, std::size_t> ids;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        ids.emplace(nodes[i], i);
    }

    std::ostringstream out;
    out << "digraph \"" << escapeMarkup(graphName) << "\" {\n"
        << "  graph [rankdir=LR, labelloc=t, fontname=\"Helvetica\", fontsize=18, "
           "ordering=out, nodesep=0.12, ranksep=0.35, label=<<b>"
        << escapeMarkup(title) << "</b>>];\n"
        << "  node [shape=box, style=\"rounded,filled\", fillcolor=\"#f4f4f4\", "
           "fontname=\"Helvetica\", fontsize=10];\n"
        << "  edge [color=\"#555555\", arrowsize=0.6];\n";
    for (std::size_t i = 0; i < dofs.size(); ++i) {
        writeDof(out, dofs[i], i);
    }
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        writeNode(out, *nodes[i], i, dofs);
    }
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        std::set<std::size_t> drivers;
        for (const Transform& transform : nodes[i]->transforms) {
            if (transform.dof && *transform.dof < dofs.size()) {
                drivers.insert(*transform.dof);
            }
        }
        for (const std::size_t dof : drivers) {
            out << "  dof" << dof << " -> n" << i << " [style=dashed, color=\"" << kDofColour
                << "\"];\n";
        }
        for (const auto& child : nodes[i]->children) {
            if (child) {
                out << "  n" << i << " -> n" << ids.at(child.get()) << ";\n";
            }
        }
    }
    out << "}\n";
    return out.str();
}

}  // namespace igstudio
