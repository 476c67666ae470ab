// The domain classifier over OpenCV's random forests, seeded, trained in parallel sub-forests
// and serialised to text.
#include <cocotte/classifier.hpp>

#include <cocotte/dataset.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <mutex>
#include <numeric>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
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
cv::Ptr<cv::ml::RTrees> train_forest(int input_count, const cv::Ptr<cv::ml::TrainData>& data,
                                     const ForestOptions& options) {
    auto trees = cv::ml::RTrees::create();
    const int depth = options.max_depth > 0 ? options.max_depth : std::max(2, 2 * input_count);
    trees->setMaxDepth(depth);
    trees->setMinSampleCount(options.min_sample_count);
    trees->setActiveVarCount(input_count);  // all variables at each split
    trees->setCalculateVarImportance(false);
    trees->setTermCriteria(
        cv::TermCriteria(cv::TermCriteria::MAX_ITER, options.trees, 0.0));  // a fixed count
    // OpenCV's generator is per thread; seeding it here makes the forest the same on any thread.
    cv::theRNG().state = options.seed == 0 ? 0x9e3779b97f4a7c15ULL : options.seed;
    if (!trees->train(data))
        throw std::runtime_error("classifier: the random forest did not train");
    return trees;
}

// The seed of sub-forest `index`: the first keeps the forest's seed, so that one sub-forest is
// the forest a single forest always was; the others take splitmix64 steps from it, streams
// unrelated to each other and to neighbouring seeds.
std::uint64_t sub_forest_seed(std::uint64_t seed, int index) {
    if (index == 0) return seed;
    std::uint64_t z = seed + static_cast<std::uint64_t>(index) * 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

// Runs task(0) .. task(count - 1), each once, on up to `threads` threads (0: the hardware's),
// the calling thread among them. Each task writes only its own results.
void run_on_threads(int count, unsigned threads, const std::function<void(int)>& task) {
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    const auto workers = static_cast<int>(std::min<unsigned>(threads, count));
    std::atomic<int> next{0};
    const auto work = [&] {
        for (int index = next++; index < count; index = next++) task(index);
    };
    std::vector<std::jthread> helpers;
    for (int w = 1; w < workers; ++w) helpers.emplace_back(work);
    work();
}

// A forest text checked against what train() writes, then read by OpenCV and checked again.
cv::Ptr<cv::ml::RTrees> restore_forest(const std::string& forest, std::size_t class_count,
                                       std::size_t input_count) {
    check_forest_document(forest, class_count, input_count);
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
        const double classes = static_cast<double>(class_count);
        for (const auto& node : trees->getNodes()) {
            if (!(node.value >= 0.0 && node.value < classes) ||
                node.value != std::floor(node.value)) {
                throw std::invalid_argument("classifier: the forest predicts a class label (" +
                                            std::to_string(node.value) + ") outside the " +
                                            std::to_string(class_count) + " classes of the model");
            }
        }
        return trees;
    } catch (const cv::Exception& error) {
        throw std::invalid_argument(std::string("classifier: cannot read the forest: ") +
                                    error.what());
    }
}

}  // namespace

Classifier::Classifier() = default;

Classifier Classifier::train(const Eigen::MatrixXd& inputs, const std::vector<SetId>& labels,
                             const ForestOptions& options, unsigned threads) {
    if (static_cast<std::size_t>(inputs.rows()) != labels.size() || labels.empty()) {
        throw std::invalid_argument("classifier: one label per training point is needed");
    }
    if (options.trees < 1) throw std::invalid_argument("classifier: at least one tree is needed");
    if (options.sub_forests < 1) {
        throw std::invalid_argument("classifier: at least one sub-forest is needed");
    }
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
    const cv::Mat samples = to_float_rows(inputs);
    const int input_count = static_cast<int>(inputs.cols());
    const int parts = std::min(options.sub_forests, options.trees);
    std::vector<cv::Ptr<cv::ml::RTrees>> trained(static_cast<std::size_t>(parts));
    std::vector<std::exception_ptr> failures(static_cast<std::size_t>(parts));
    run_on_threads(parts, threads, [&](int part) {
        try {
            ForestOptions one = options;
            one.trees = options.trees / parts + (part < options.trees % parts ? 1 : 0);
            one.seed = sub_forest_seed(options.seed, part);
            // Each sub-forest its own copy of the data: OpenCV's training data is not meant to
            // be shared between threads.
            const auto data =
                cv::ml::TrainData::create(samples.clone(), cv::ml::ROW_SAMPLE, responses.clone());
            trained[static_cast<std::size_t>(part)] = train_forest(input_count, data, one);
        } catch (...) {
            failures[static_cast<std::size_t>(part)] = std::current_exception();
        }
    });
    for (const std::exception_ptr& failure : failures) {
        if (failure) std::rethrow_exception(failure);
    }
    for (auto& trees : trained) {
        classifier.forests_.push_back(std::make_shared<const Forest>(Forest{std::move(trees)}));
    }
    return classifier;
}

std::vector<int> Classifier::votes(const double* inputs, std::size_t count) const {
    // OpenCV compares the inputs as floats.
    std::vector<float> sample(inputs, inputs + count);
    // Every tree's vote, walked here as OpenCV's own prediction walks it (an ordered split sends
    // a value <= its threshold left), counted over all the sub-forests at once; OpenCV's
    // getVotes gives the same counts at several times the cost. restore() checked that every
    // node index is inside its forest and every leaf names one of the classes.
    std::vector<int> counts(classes_.size(), 0);
    for (const auto& forest : forests_) {
        if (static_cast<int>(count) != forest->trees->getVarCount()) {
            throw std::invalid_argument("classifier: " + std::to_string(count) +
                                        " inputs for a forest over " +
                                        std::to_string(forest->trees->getVarCount()));
        }
        const auto& nodes = forest->trees->getNodes();
        const auto& splits = forest->trees->getSplits();
        for (int node : forest->trees->getRoots()) {
            while (nodes[static_cast<std::size_t>(node)].split >= 0) {
                const auto& at = nodes[static_cast<std::size_t>(node)];
                const auto& split = splits[static_cast<std::size_t>(at.split)];
                node =
                    sample[static_cast<std::size_t>(split.varIdx)] <= split.c ? at.left : at.right;
            }
            ++counts[static_cast<std::size_t>(nodes[static_cast<std::size_t>(node)].value)];
        }
    }
    return counts;
}

SetId Classifier::predict(const double* inputs, std::size_t count) const {
    if (classes_.empty()) throw std::logic_error("classifier: not trained");
    if (forests_.empty()) return classes_.front();
    const std::vector<int> counts = votes(inputs, count);
    // max_element keeps the first of equal counts: the smallest set id.
    const auto best = std::max_element(counts.begin(), counts.end());
    return classes_[static_cast<std::size_t>(best - counts.begin())];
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
    if (forests_.empty()) return margins;
    std::vector<double> row;
    for (Eigen::Index i = 0; i < inputs.rows(); ++i) {
        copy_row(inputs, i, row);
        std::vector<int> counts = votes(row.data(), row.size());
        std::partial_sort(counts.begin(), counts.begin() + 2, counts.end(), std::greater<>());
        const int total = std::accumulate(counts.begin(), counts.end(), 0);
        margins[static_cast<std::size_t>(i)] =
            total > 0 ? static_cast<double>(counts[0] - counts[1]) / total : 0.0;
    }
    return margins;
}

int Classifier::trees() const {
    int count = 0;
    for (const auto& forest : forests_) count += static_cast<int>(forest->trees->getRoots().size());
    return count;
}

std::vector<std::string> Classifier::serialized_forests() const {
    std::vector<std::string> texts;
    for (const auto& forest : forests_) {
        cv::FileStorage storage(".json", cv::FileStorage::WRITE | cv::FileStorage::MEMORY |
                                             cv::FileStorage::FORMAT_JSON);
        forest->trees->write(storage);
        texts.push_back(storage.releaseAndGetString());
    }
    return texts;
}

Classifier Classifier::restore(std::vector<SetId> classes, const std::vector<std::string>& forests,
                               std::size_t input_count) {
    Classifier classifier;
    classifier.classes_ = std::move(classes);
    if (classifier.classes_.empty()) throw std::invalid_argument("classifier: no classes");
    if (!std::is_sorted(classifier.classes_.begin(), classifier.classes_.end())) {
        throw std::invalid_argument("classifier: classes must be sorted");
    }
    if (classifier.classes_.size() == 1) {
        if (!forests.empty()) throw std::invalid_argument("classifier: a forest for one class");
        return classifier;
    }
    if (forests.empty()) throw std::invalid_argument("classifier: no forest for several classes");
    if (input_count == 0) throw std::invalid_argument("classifier: a forest over no inputs");
    for (std::size_t f = 0; f < forests.size(); ++f) {
        try {
            classifier.forests_.push_back(std::make_shared<const Forest>(
                Forest{restore_forest(forests[f], classifier.classes_.size(), input_count)}));
        } catch (const std::invalid_argument& error) {
            if (forests.size() == 1) throw;
            throw std::invalid_argument("sub-forest " + std::to_string(f) + ": " + error.what());
        }
    }
    return classifier;
}

Classifier Classifier::restore(std::vector<SetId> classes, const std::string& forest,
                               std::size_t input_count) {
    // A single class has no forest: its empty text is no forest at all.
    if (classes.size() == 1 && forest.empty()) {
        return restore(std::move(classes), std::vector<std::string>{}, input_count);
    }
    return restore(std::move(classes), std::vector<std::string>{forest}, input_count);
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
    forest.forest_ = std::make_shared<const Forest>(
        Forest{train_forest(static_cast<int>(inputs.cols()), data, options)});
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
