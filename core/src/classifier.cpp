// The domain classifier over OpenCV's random forest, seeded and serialised to text.
#include <cocotte/classifier.hpp>

#include <cocotte/dataset.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

namespace cocotte {

struct Classifier::Forest {
    cv::Ptr<cv::ml::RTrees> trees;
};

namespace {

cv::Mat to_float_rows(const Eigen::MatrixXd& inputs) {
    cv::Mat samples(static_cast<int>(inputs.rows()), static_cast<int>(inputs.cols()), CV_32F);
    for (int i = 0; i < samples.rows; ++i) {
        for (int j = 0; j < samples.cols; ++j)
            samples.at<float>(i, j) = static_cast<float>(inputs(i, j));
    }
    return samples;
}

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

// OpenCV keeps a forest's numbers as floats: a double beyond float range becomes infinity,
// which it then writes as ".Inf", and the saved model is no longer JSON. The forests written
// here nest five levels deep; far deeper is damage, refused before it can exhaust the stack.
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

// OpenCV's reader trusts its file: given damaged metadata or trees it builds a forest whose
// predict() and write() read outside their arrays. So the document is checked first against
// what train() writes: `inputs` ordered variables, a categorical response, full binary trees.
void check_forest_document(const std::string& text, std::size_t class_count, std::size_t inputs) {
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
    // Without its training parameters OpenCV reads the forest with its own defaults, then
    // writes a cross-validation count that it refuses to read back: a model file that loads
    // but cannot be saved and loaded again.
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
}

// The one forest setup of the classifier and the regression baseline; `data`'s response type
// (categorical or ordered) makes it a classifier or a regressor.
cv::Ptr<cv::ml::RTrees> train_forest(const Eigen::MatrixXd& inputs,
                                     const cv::Ptr<cv::ml::TrainData>& data,
                                     const ForestOptions& options) {
    auto trees = cv::ml::RTrees::create();
    const int depth = options.max_depth > 0 ? options.max_depth
                                            : std::max(2, 2 * static_cast<int>(inputs.cols()));
    trees->setMaxDepth(depth);
    trees->setMinSampleCount(options.min_sample_count);
    trees->setActiveVarCount(static_cast<int>(inputs.cols()));  // all variables at each split
    trees->setCalculateVarImportance(false);
    trees->setTermCriteria(
        cv::TermCriteria(cv::TermCriteria::MAX_ITER, options.trees, 0.0));  // a fixed count
    // OpenCV's generator is per thread; seeding it here makes the forest the same on any thread.
    cv::theRNG().state = options.seed == 0 ? 0x9e3779b97f4a7c15ULL : options.seed;
    if (!trees->train(data))
        throw std::runtime_error("classifier: the random forest did not train");
    return trees;
}

}  // namespace

Classifier::Classifier() = default;

Classifier Classifier::train(const Eigen::MatrixXd& inputs, const std::vector<SetId>& labels,
                             const ForestOptions& options) {
    if (static_cast<std::size_t>(inputs.rows()) != labels.size() || labels.empty()) {
        throw std::invalid_argument("classifier: one label per training point is needed");
    }
    if (options.trees < 1) throw std::invalid_argument("classifier: at least one tree is needed");
    Classifier classifier;
    classifier.classes_ = labels;
    std::sort(classifier.classes_.begin(), classifier.classes_.end());
    classifier.classes_.erase(std::unique(classifier.classes_.begin(), classifier.classes_.end()),
                              classifier.classes_.end());
    if (classifier.classes_.size() == 1) return classifier;

    cv::Mat responses(static_cast<int>(labels.size()), 1, CV_32S);
    for (std::size_t i = 0; i < labels.size(); ++i) {
        const auto position =
            std::lower_bound(classifier.classes_.begin(), classifier.classes_.end(), labels[i]);
        responses.at<int>(static_cast<int>(i)) =
            static_cast<int>(position - classifier.classes_.begin());
    }
    auto data = cv::ml::TrainData::create(to_float_rows(inputs), cv::ml::ROW_SAMPLE, responses);
    classifier.forest_ =
        std::make_shared<const Forest>(Forest{train_forest(inputs, data, options)});
    return classifier;
}

SetId Classifier::predict(const double* inputs, std::size_t count) const {
    if (classes_.empty()) throw std::logic_error("classifier: not trained");
    if (!forest_) return classes_.front();
    cv::Mat sample(1, static_cast<int>(count), CV_32F);
    for (std::size_t j = 0; j < count; ++j)
        sample.at<float>(0, static_cast<int>(j)) = static_cast<float>(inputs[j]);
    const float label = forest_->trees->predict(sample);
    const long index = std::lround(label);
    if (index < 0 || static_cast<std::size_t>(index) >= classes_.size()) {
        throw std::logic_error("classifier: the forest predicted an unknown class");
    }
    return classes_[static_cast<std::size_t>(index)];
}

std::vector<SetId> Classifier::predict(const Eigen::MatrixXd& inputs) const {
    std::vector<SetId> out(static_cast<std::size_t>(inputs.rows()));
    std::vector<double> row;
    for (Eigen::Index i = 0; i < inputs.rows(); ++i) {
        copy_row(inputs, i, row);
        out[i] = predict(row.data(), row.size());
    }
    return out;
}

std::vector<double> Classifier::vote_margins(const Eigen::MatrixXd& inputs) const {
    if (classes_.empty()) throw std::logic_error("classifier: not trained");
    std::vector<double> margins(static_cast<std::size_t>(inputs.rows()), 1.0);
    if (!forest_ || inputs.rows() == 0) return margins;
    cv::Mat votes;  // a header row of class labels, then one row of vote counts per sample
    forest_->trees->getVotes(to_float_rows(inputs), votes, 0);
    for (int i = 0; i < static_cast<int>(margins.size()); ++i) {
        int total = 0;
        int first = 0;
        int second = 0;
        for (int c = 0; c < votes.cols; ++c) {
            const int count = votes.at<int>(i + 1, c);
            total += count;
            if (count > first) {
                second = first;
                first = count;
            } else if (count > second) {
                second = count;
            }
        }
        margins[static_cast<std::size_t>(i)] =
            total > 0 ? static_cast<double>(first - second) / total : 0.0;
    }
    return margins;
}

int Classifier::trees() const {
    if (!forest_) return 0;
    return static_cast<int>(forest_->trees->getRoots().size());
}

std::string Classifier::serialized_forest() const {
    if (!forest_) return {};
    cv::FileStorage storage(
        ".json", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_JSON);
    forest_->trees->write(storage);
    return storage.releaseAndGetString();
}

Classifier Classifier::restore(std::vector<SetId> classes, const std::string& forest,
                               std::size_t input_count) {
    Classifier classifier;
    classifier.classes_ = std::move(classes);
    if (classifier.classes_.empty()) throw std::invalid_argument("classifier: no classes");
    if (!std::is_sorted(classifier.classes_.begin(), classifier.classes_.end())) {
        throw std::invalid_argument("classifier: classes must be sorted");
    }
    if (classifier.classes_.size() == 1) {
        if (!forest.empty()) throw std::invalid_argument("classifier: a forest for one class");
        return classifier;
    }
    if (input_count == 0) throw std::invalid_argument("classifier: a forest over no inputs");
    check_forest_document(forest, classifier.classes_.size(), input_count);
    try {
        cv::FileStorage storage(
            forest, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_JSON);
        auto trees = cv::ml::RTrees::create();
        trees->read(storage.root());
        if (!trees->isTrained() || trees->getRoots().empty() ||
            trees->getVarCount() != static_cast<int>(input_count)) {
            throw std::invalid_argument("classifier: the forest is empty or damaged");
        }
        // What OpenCV built from the checked document: every index within its array.
        const auto& nodes = trees->getNodes();
        const auto& splits = trees->getSplits();
        const auto node_count = static_cast<int>(nodes.size());
        for (int root : trees->getRoots()) {
            if (root < 0 || root >= node_count) damaged("a tree without a root");
        }
        for (const auto& node : nodes) {
            if (node.split < 0) continue;
            if (node.split >= static_cast<int>(splits.size()) || node.left < 0 ||
                node.left >= node_count || node.right < 0 || node.right >= node_count) {
                damaged("a split without two children");
            }
            const int var = splits[static_cast<std::size_t>(node.split)].varIdx;
            if (var < 0 || var >= static_cast<int>(input_count)) damaged("a split on no input");
        }
        // Every node must name one of the given classes (labels are class positions).
        const double class_count = static_cast<double>(classifier.classes_.size());
        for (const auto& node : trees->getNodes()) {
            if (!(node.value >= 0.0 && node.value < class_count) ||
                node.value != std::floor(node.value)) {
                throw std::invalid_argument("classifier: the forest predicts a class label (" +
                                            std::to_string(node.value) + ") outside the " +
                                            std::to_string(classifier.classes_.size()) +
                                            " classes of the model");
            }
        }
        classifier.forest_ = std::make_shared<const Forest>(Forest{trees});
    } catch (const cv::Exception& error) {
        throw std::invalid_argument(std::string("classifier: cannot read the forest: ") +
                                    error.what());
    }
    return classifier;
}

struct RegressionForest::Forest {
    cv::Ptr<cv::ml::RTrees> trees;
};

RegressionForest RegressionForest::train(const Eigen::MatrixXd& inputs,
                                         const Eigen::VectorXd& values,
                                         const ForestOptions& options) {
    if (inputs.rows() != values.size() || values.size() == 0 || inputs.cols() == 0) {
        throw std::invalid_argument("regression forest: one value per training point is needed");
    }
    if (options.trees < 1) {
        throw std::invalid_argument("regression forest: at least one tree is needed");
    }
    cv::Mat responses(static_cast<int>(values.size()), 1, CV_32F);
    for (Eigen::Index i = 0; i < values.size(); ++i) {
        responses.at<float>(static_cast<int>(i)) = static_cast<float>(values[i]);
    }
    // Every input ordered and the response too: OpenCV then grows regression trees.
    cv::Mat types(static_cast<int>(inputs.cols()) + 1, 1, CV_8U, cv::Scalar(cv::ml::VAR_ORDERED));
    auto data = cv::ml::TrainData::create(to_float_rows(inputs), cv::ml::ROW_SAMPLE, responses,
                                          cv::noArray(), cv::noArray(), cv::noArray(), types);
    RegressionForest forest;
    forest.forest_ = std::make_shared<const Forest>(Forest{train_forest(inputs, data, options)});
    return forest;
}

Eigen::VectorXd RegressionForest::predict(const Eigen::MatrixXd& inputs) const {
    if (!forest_) throw std::logic_error("regression forest: not trained");
    const cv::Mat samples = to_float_rows(inputs);
    Eigen::VectorXd out(inputs.rows());
    for (int i = 0; i < samples.rows; ++i) {
        out[i] = static_cast<double>(forest_->trees->predict(samples.row(i)));
    }
    return out;
}

std::size_t RegressionForest::leaves() const {
    if (!forest_) return 0;
    std::size_t count = 0;
    for (const auto& node : forest_->trees->getNodes()) {
        if (node.split < 0) ++count;
    }
    return count;
}

int RegressionForest::trees() const {
    return forest_ ? static_cast<int>(forest_->trees->getRoots().size()) : 0;
}

}  // namespace cocotte
