// The outline of a COCOTTE+ model's submodels: what the inspector shows under a top-level model.
#include "submodel_tree.hpp"

#include <algorithm>

namespace cocotte::views::detail {
namespace {

bool is_plus_trace(const Trace& trace) {
    return std::any_of(trace.steps.begin(), trace.steps.end(),
                       [](const TraceStep& step) { return step.kind == TraceStep::Kind::pair; });
}

std::string node_text(const TimelineSet& node, const std::vector<std::string>& output_names) {
    int cost = 0;
    std::string families;
    if (node.models) {
        for (std::size_t j = 0; j < node.models->size(); ++j) {
            const DimensionModel& model = (*node.models)[j];
            cost += model.complexity;
            if (!families.empty()) families += ", ";
            families +=
                (j < output_names.size() ? output_names[j] : "output " + std::to_string(j)) + " " +
                std::to_string(model.complexity);
        }
    }
    const std::size_t n = node.points.size();
    return (node.children.empty() ? "point " : "node ") + std::to_string(node.id) + ": " +
           std::to_string(n) + (n == 1 ? " point" : " points") + ", cost " + std::to_string(cost) +
           (families.empty() ? "" : " (" + families + ")");
}

}  // namespace

std::vector<SubmodelLine> submodel_tree(const Timeline& timeline, std::size_t group, SetId root,
                                        const std::vector<std::string>& output_names,
                                        std::size_t max_lines) {
    std::vector<SubmodelLine> lines;
    if (!is_plus_trace(timeline.trace())) return lines;
    const TimelineSet* top = timeline.node(group, root);
    if (top == nullptr || top->children.empty() || max_lines == 0) return lines;
    // At a steal, the thief's new node is [thief, stolen]: both are marked under it.
    SetId stolen = PlusForest::kNoParent;
    SetId thief = PlusForest::kNoParent;
    if (const TraceStep* step = timeline.last_step();
        step != nullptr && step->kind == TraceStep::Kind::pair && step->group() == group &&
        step->pair.outcome == PlusPairStep::Outcome::steal) {
        stolen = step->pair.stolen;
        thief = step->pair.thief;
    }
    std::size_t total = 0;
    std::vector<std::pair<SetId, std::size_t>> stack{{root, 0}};
    while (!stack.empty()) {
        const auto [id, depth] = stack.back();
        stack.pop_back();
        const TimelineSet* node = timeline.node(group, id);
        if (node == nullptr) continue;
        ++total;
        if (lines.size() < max_lines) {
            lines.push_back(
                SubmodelLine{depth, id, node_text(*node, output_names), id == stolen, id == thief});
        }
        for (auto child = node->children.rbegin(); child != node->children.rend(); ++child) {
            stack.emplace_back(*child, depth + 1);
        }
    }
    if (total > lines.size()) {
        SubmodelLine& last = lines.back();
        last.text = "... and " + std::to_string(total - lines.size() + 1) + " more submodels";
        last.stolen = last.thief = false;
    }
    return lines;
}

}  // namespace cocotte::views::detail
