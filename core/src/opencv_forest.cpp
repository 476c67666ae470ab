// Reading the forests OpenCV's RTrees wrote (model files of versions 1 and 2) into our nodes,
// after checking the document against what training wrote: the files predict as they did.
#include <cocotte/random_forest.hpp>

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace cocotte {
namespace {

[[noreturn]] void damaged(const std::string& what) {
    throw std::invalid_argument("classifier: the forest is damaged: " + what);
}

bool is_whole(const nlohmann::json& value, long long low, long long high) {
    if (!value.is_number()) return false;
    const double number = value.get<double>();
    return number == std::floor(number) && number >= static_cast<double>(low) &&
           number <= static_cast<double>(high);
}

const nlohmann::json& field(const nlohmann::json& object, const char* name) {
    const auto found = object.find(name);
    if (found == object.end()) damaged(std::string("no '") + name + "'");
    return *found;
}

void expect_whole(const nlohmann::json& object, const char* name, long long value) {
    if (!is_whole(field(object, name), value, value)) {
        damaged(std::string("'") + name + "' should be " + std::to_string(value));
    }
}

// OpenCV kept a forest's numbers as floats: a threshold beyond float range was infinity to it,
// never something its training wrote. Its forests nest five levels deep; far deeper is damage,
// refused before it can exhaust the stack.
void check_numbers_fit_a_float(const nlohmann::json& value, int depth) {
    constexpr int kNestingLimit = 16;
    if (depth > kNestingLimit) damaged("nested deeper than a forest");
    if (value.is_number()) {
        if (!(std::abs(value.get<double>()) <= std::numeric_limits<float>::max())) {
            damaged("a number beyond the range of a float");
        }
    } else if (value.is_structured()) {
        for (const auto& element : value) check_numbers_fit_a_float(element, depth + 1);
    }
}

// One tree: OpenCV links its nodes in preorder, a node with a split taking the next two
// subtrees as children, and never checks that they exist; an unfinished tree sends predict()
// outside the node array. Returns the index after the subtree that starts at `index`.
std::size_t check_subtree(const nlohmann::json& nodes, std::size_t index, int depth,
                          std::size_t inputs, std::size_t labels) {
    // OpenCV's own depth limit for a tree is far below this; it bounds the recursion.
    constexpr int kDepthLimit = 1000;
    if (depth > kDepthLimit) damaged("a tree deeper than " + std::to_string(kDepthLimit));
    if (index >= nodes.size()) damaged("a tree ends before its last split has two children");
    const nlohmann::json& node = nodes[index];
    if (!node.is_object()) damaged("a node is not an object");
    expect_whole(node, "depth", depth);
    if (!field(node, "value").is_number()) damaged("a node's 'value' is not a number");
    if (!is_whole(field(node, "norm_class_idx"), 0, static_cast<long long>(labels) - 1)) {
        damaged("a node's 'norm_class_idx' is not one of the class labels");
    }
    const auto splits = node.find("splits");
    if (splits == node.end()) return index + 1;
    // Forests here are trained without surrogates and with ordered inputs only: one split, on
    // an input, by a threshold.
    if (!splits->is_array() || splits->size() != 1 || !(*splits)[0].is_object()) {
        damaged("a node's 'splits' should hold one split");
    }
    const nlohmann::json& split = (*splits)[0];
    if (!is_whole(field(split, "var"), 0, static_cast<long long>(inputs) - 1)) {
        damaged("a split on an input that does not exist");
    }
    const bool le = split.contains("le");
    const bool gt = split.contains("gt");
    if (le == gt || split.contains("in") || split.contains("not_in")) {
        damaged("a split should have one threshold, 'le' or 'gt'");
    }
    const nlohmann::json& threshold = split[le ? "le" : "gt"];
    if (!threshold.is_number() || !std::isfinite(threshold.get<double>())) {
        damaged("a split's threshold is not a finite number");
    }
    index = check_subtree(nodes, index + 1, depth + 1, inputs, labels);
    return check_subtree(nodes, index, depth + 1, inputs, labels);
}

// The document, checked against what OpenCV's training wrote: `inputs` ordered variables, a
// categorical response, full binary trees. (OpenCV's own reader trusted its file.)
nlohmann::json check_forest_document(const std::string& text, std::size_t class_count,
                                     std::size_t inputs) {
    // OpenCV keeps the first of two equal keys, nlohmann the last: with a key twice in an
    // object, the checks below would check another forest than the one OpenCV builds.
    std::vector<std::set<std::string>> keys_per_object;
    bool duplicate_key = false;
    const nlohmann::json::parser_callback_t note_keys =
        [&](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
            using Event = nlohmann::json::parse_event_t;
            if (event == Event::object_start) {
                keys_per_object.emplace_back();
            } else if (event == Event::object_end && !keys_per_object.empty()) {
                keys_per_object.pop_back();
            } else if (event == Event::key && !keys_per_object.empty() &&
                       !keys_per_object.back().insert(parsed.get<std::string>()).second) {
                duplicate_key = true;
            }
            return true;
        };
    const nlohmann::json document = nlohmann::json::parse(text, note_keys, false);
    if (document.is_discarded() || !document.is_object()) damaged("not a JSON object");
    if (duplicate_key) damaged("a key appears twice in one object");
    check_numbers_fit_a_float(document, 0);
    const auto n = static_cast<long long>(inputs);
    expect_whole(document, "format", 3);
    expect_whole(document, "is_classifier", 1);
    expect_whole(document, "var_all", n + 1);
    expect_whole(document, "var_count", n);
    expect_whole(document, "ord_var_count", n);
    expect_whole(document, "cat_var_count", 1);
    // The training parameters, as OpenCV's training wrote them: the OpenCV program refused a
    // forest without them (it would have written one it could not read back), and so does this.
    const nlohmann::json& parameters = field(document, "training_params");
    if (!parameters.is_object()) damaged("'training_params' is not an object");
    expect_whole(parameters, "use_surrogates", 0);
    expect_whole(parameters, "cross_validation_folds", 0);
    for (const char* name : {"max_categories", "max_depth", "min_sample_count", "nactive_vars"}) {
        if (!is_whole(field(parameters, name), 0, 1 << 30)) {
            damaged(std::string("'training_params.") + name + "' is not a whole number");
        }
    }
    for (const char* name : {"global_var_idx", "var_idx", "var_type", "cat_ofs", "cat_count",
                             "cat_map", "class_labels", "missing_subst", "trees"}) {
        const auto found = document.find(name);
        if (found != document.end() && std::string(name) != "global_var_idx" &&
            !found->is_array()) {
            damaged(std::string("'") + name + "' is not an array");
        }
    }
    if (document.contains("var_idx")) {
        const nlohmann::json& var_idx = document["var_idx"];
        if (var_idx.size() != inputs) damaged("'var_idx' should list every input");
        for (std::size_t i = 0; i < inputs; ++i) {
            const auto at = static_cast<long long>(i);
            if (!is_whole(var_idx[i], at, at)) damaged("'var_idx' should list the inputs in order");
        }
    }
    const nlohmann::json& var_type = field(document, "var_type");
    if (var_type.size() != inputs + 1) damaged("'var_type' should have one entry per variable");
    for (std::size_t i = 0; i <= inputs; ++i) {
        if (!is_whole(var_type[i], i < inputs ? 0 : 1, i < inputs ? 0 : 1)) {
            damaged("'var_type' should make the inputs ordered and the class categorical");
        }
    }
    if (document.contains("cat_map") || document.contains("cat_count")) {
        damaged("categorical inputs are not used here");
    }
    const nlohmann::json& labels = field(document, "class_labels");
    if (labels.empty() || labels.size() > class_count) damaged("'class_labels' is not the classes");
    for (std::size_t i = 0; i < labels.size(); ++i) {
        const long long low = i == 0 ? 0 : labels[i - 1].get<long long>() + 1;
        if (!is_whole(labels[i], low, static_cast<long long>(class_count) - 1)) {
            damaged("'class_labels' should rise through the class positions");
        }
    }
    const nlohmann::json& trees = field(document, "trees");
    expect_whole(document, "ntrees", static_cast<long long>(trees.size()));
    if (trees.empty()) damaged("no tree");
    for (const nlohmann::json& tree : trees) {
        if (!tree.is_object() || !field(tree, "nodes").is_array()) damaged("a tree has no nodes");
        const nlohmann::json& nodes = tree["nodes"];
        if (check_subtree(nodes, 0, 0, inputs, labels.size()) != nodes.size()) {
            damaged("a tree has nodes after its last leaf");
        }
    }
    return document;
}

// The index after the subtree that starts at `index` (check_subtree made sure it ends).
std::size_t subtree_end(const nlohmann::json& nodes, std::size_t index) {
    std::size_t open = 1;
    for (; open > 0; ++index) open += nodes[index].contains("splits") ? 1 : -1;
    return index;
}

// Appends the subtree at `index` in our preorder: the side where OpenCV sent a value <= the
// threshold first. OpenCV compared floats, so the threshold becomes the largest double that
// rounds to it or below.
void convert_subtree(const nlohmann::json& nodes, std::size_t index, std::size_t class_count,
                     std::vector<std::int32_t>& inputs, std::vector<double>& values) {
    const nlohmann::json& node = nodes[index];
    // OpenCV checked every node's class, splits' too.
    const double label = node["value"].get<double>();
    if (!(label >= 0.0 && label < static_cast<double>(class_count)) || label != std::floor(label)) {
        damaged("a node predicts a class label (" + std::to_string(label) + ") outside the " +
                std::to_string(class_count) + " classes of the model");
    }
    const auto splits = node.find("splits");
    if (splits == node.end()) {
        inputs.push_back(-1);
        values.push_back(label);
        return;
    }
    const nlohmann::json& split = (*splits)[0];
    const bool le = split.contains("le");
    const auto threshold = static_cast<float>(split[le ? "le" : "gt"].get<double>());
    inputs.push_back(split["var"].get<std::int32_t>());
    values.push_back(float_threshold_as_double(threshold));
    const std::size_t left = index + 1;
    const std::size_t right = subtree_end(nodes, left);
    // OpenCV's "gt" (an inverted split) sends a value <= the threshold right.
    convert_subtree(nodes, le ? left : right, class_count, inputs, values);
    convert_subtree(nodes, le ? right : left, class_count, inputs, values);
}

}  // namespace

void read_opencv_forest(const std::string& text, std::size_t class_count, std::size_t input_count,
                        DecisionForest& forest) {
    const nlohmann::json document = check_forest_document(text, class_count, input_count);
    std::vector<std::int32_t> inputs;
    std::vector<double> values;
    for (const nlohmann::json& tree : document["trees"]) {
        inputs.clear();
        values.clear();
        convert_subtree(tree["nodes"], 0, class_count, inputs, values);
        forest.add_tree(inputs, values, input_count, class_count);
    }
}

}  // namespace cocotte
